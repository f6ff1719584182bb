//! Print the vehicle speed figures (same functions as `ringtire bench`).
fn main() {
    println!(
        "vehicle_mf_rtf {:.1}",
        ringtire_vehicle::bench::vehicle_mf_rtf()
    );
    println!(
        "vehicle_ring_rtf {:.1}",
        ringtire_vehicle::bench::vehicle_ring_rtf()
    );
}
