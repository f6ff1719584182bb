//! Prints the cost of one `Road::height` call for each kind of road (wall-clock, the
//! fastest of repeated sweeps): `cargo run --release -p ringtire-road --example road_costs`.

fn main() {
    for (name, ns) in ringtire_road::bench::height_costs(1.0) {
        println!("{name:<28} {ns:>8.1} ns");
    }
}
