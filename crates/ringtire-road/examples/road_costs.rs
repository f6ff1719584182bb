//! Prints the cost of one `Road::height` call for each kind of road, as wall-clock and as
//! thread CPU time (the latter is less sensitive to a loaded machine):
//! `cargo run --release -p ringtire-road --example road_costs`.

fn main() {
    for (name, c) in ringtire_road::bench::height_costs(1.0) {
        println!(
            "{name:<28} {:>8.1} ns wall {:>8.1} ns cpu",
            c.wall_ns, c.cpu_ns
        );
    }
}
