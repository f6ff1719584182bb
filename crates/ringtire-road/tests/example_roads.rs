//! Every example road in `data/roads` loads and gives finite heights.

use std::path::Path;

use ringtire_road::{Road, RoadConfig};

#[test]
fn example_roads_load() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/roads");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let road = RoadConfig::load(&path).unwrap_or_else(|e| panic!("{e}"));
        for i in 0..200 {
            let (x, y) = (-5.0 + 0.3 * i as f64, -2.0 + 0.02 * i as f64);
            assert!(road.height(x, y).is_finite(), "{}", path.display());
        }
        n += 1;
    }
    assert!(n >= 8);
}

#[test]
fn oblique_cleat_example_is_the_seed_obstacle() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/roads/oblique_cleat.toml");
    let road = RoadConfig::load(&path).unwrap();
    // on the centre line the 20 mm cleat is 20/cos(43.5°) mm long along x
    let lx = 0.020 / 43.5f64.to_radians().cos();
    assert_eq!(road.height(2.0 + 0.5 * lx, 0.0), 0.010);
    assert_eq!(road.height(2.0 + lx + 1e-4, 0.0), 0.0);
}
