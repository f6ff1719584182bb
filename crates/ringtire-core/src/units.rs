//! Unit conversions at the file boundary that must be exact for decimal inputs.

/// Pressure in Pa of `bar` given in bar: the f64 nearest to the decimal value written,
/// times 10⁵ (the decimal point moved, not a binary product), so that a file's `2.2` bar
/// is exactly the 220000 Pa an SI-unit .tir writes as NOMPRES. `bar * 1e5` gives
/// 220000.00000000003 there, which makes the Magic Formula's pressure terms (dpi) a
/// rounding residue instead of exactly zero, and costs a `powf` per evaluation.
/// Non-finite values pass through as `bar * 1e5`.
pub fn pascal_from_bar(bar: f64) -> f64 {
    // `{}` prints the shortest decimal that reads back as `bar`; appending the exponent
    // and parsing rounds the scaled decimal correctly.
    format!("{bar}e5")
        .parse()
        .ok()
        .filter(|p: &f64| p.is_finite())
        .unwrap_or(bar * 1e5)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimal_bars_give_the_nearest_pascals() {
        assert_eq!(2.2 * 1e5, 220000.00000000003);
        assert_eq!(pascal_from_bar(2.2), 220000.0);
        // every value with up to three decimals maps to its exact integer-ish Pa value
        for k in 0..100_000u32 {
            let bar: f64 = format!("{}.{:03}", k / 1000, k % 1000).parse().unwrap();
            assert_eq!(pascal_from_bar(bar), f64::from(k) * 100.0, "{bar} bar");
        }
        assert_eq!(pascal_from_bar(1e-3), 100.0);
        assert_eq!(pascal_from_bar(-1.5), -150000.0);
        assert!(pascal_from_bar(f64::NAN).is_nan());
        assert_eq!(pascal_from_bar(f64::INFINITY), f64::INFINITY);
    }
}
