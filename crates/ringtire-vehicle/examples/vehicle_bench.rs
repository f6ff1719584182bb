//! Print the vehicle speed figures (same functions as `ringtire bench`); an argument `mf` or
//! `ring` runs only that figure (for profiling).
fn main() {
    let only = std::env::args().nth(1);
    let run = |name: &str| only.as_deref().is_none_or(|o| o == name);
    if run("mf") {
        println!(
            "vehicle_mf_rtf {:.1}",
            ringtire_vehicle::bench::vehicle_mf_rtf()
        );
    }
    if run("ring") {
        println!(
            "vehicle_ring_rtf {:.1}",
            ringtire_vehicle::bench::vehicle_ring_rtf()
        );
    }
}
