//! Prints one full evaluation: `cargo run -p ringtire-mf --example spot -- FILE FZ KAPPA ALPHA GAMMA VX`.
use ringtire_mf::{MagicFormula, MfInput};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let tyre = MagicFormula::from_file(args[1].as_ref())?;
    let v: Vec<f64> = args[2..]
        .iter()
        .map(|s| s.parse())
        .collect::<Result<_, _>>()?;
    let input = MfInput::new(v[0], v[4])
        .with_slip(v[1], v[2])
        .with_camber(v[3]);
    println!("{:#?}", tyre.evaluate(&input));
    for w in tyre.warnings() {
        println!("warning: {w}");
    }
    Ok(())
}
