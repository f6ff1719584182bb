//! Prints the two rig speed figures of `ringtire bench` (`rig_flat_rtf`,
//! `rig_oblique_cleat_rtf`) without building the CLI:
//! `cargo run --release -p ringtire-tire --example ring_bench`.

fn main() {
    println!("rig_flat_rtf {:.1}", ringtire_tire::rig::rig_flat_rtf());
    println!(
        "rig_oblique_cleat_rtf {:.1}",
        ringtire_tire::envelope::bench::rig_oblique_cleat_rtf()
    );
}
