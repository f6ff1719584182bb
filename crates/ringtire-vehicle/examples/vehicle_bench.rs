//! Print the `vehicle_mf_rtf` figure (same function as `ringtire bench`).
fn main() {
    println!(
        "vehicle_mf_rtf {:.1}",
        ringtire_vehicle::bench::vehicle_mf_rtf()
    );
}
