//! The three tyre models behind one trait on the same rig maneuver: the MF steady state,
//! the MF with first-order relaxation and the rigid ring agree in steady state with the
//! MF, and the relaxed MF lags with the MF's σy.

use ringtire_mf::{MagicFormula, MfInput};
use ringtire_tire::{
    EffectivePlane, MfRelaxed, MfSteady, Rig, RigConfig, RigidRing, RingOverrides, Tire,
};

const TIR: &str = "../../data/tir/TNO_car205_60R15.tir";

fn mf() -> MagicFormula {
    MagicFormula::from_file(TIR.as_ref()).expect("TNO tir parses")
}

/// Hub Fy over time on `cfg` (RK4 at 0.5 ms) and the final contact load.
fn hub_fy<T: Tire>(tire: T, cfg: &str, duration: f64) -> (Vec<f64>, f64) {
    let cfg: RigConfig = toml::from_str(cfg).unwrap();
    let mut rig = Rig::new(tire, cfg, EffectivePlane::level(0.0)).unwrap();
    let i = rig.channels().iter().position(|c| c.name == "fy").unwrap();
    let iz = rig
        .channels()
        .iter()
        .position(|c| c.name == "contact.fz")
        .unwrap();
    let mut row = vec![0.0; rig.channels().len()];
    let h = 5e-4;
    let fy = (0..(duration / h) as usize)
        .map(|_| {
            rig.step(h);
            rig.sample(&mut row);
            assert!(row.iter().all(|v| v.is_finite()));
            row[i]
        })
        .collect();
    (fy, row[iz])
}

#[test]
fn all_three_models_reach_the_mf_steady_state_on_the_same_maneuver() {
    let cfg = "speed_kmh = 39.0\nfz_n = 4000.0\nslip_angle_deg = 2.0";
    let results = [
        ("mf_steady", hub_fy(MfSteady::new(mf()), cfg, 1.0)),
        ("mf_relaxed", hub_fy(MfRelaxed::new(mf()), cfg, 1.0)),
        (
            "rigid_ring",
            hub_fy(
                RigidRing::new(mf(), &RingOverrides::default()).unwrap(),
                cfg,
                1.0,
            ),
        ),
    ];
    for (name, (fy, fz)) in results {
        // At each model's own contact load (the ring's contact also carries the belt's
        // weight); 0.5 %: the free-rolling slip from rolling resistance is not zero.
        let reference = mf()
            .evaluate(&MfInput::new(fz, 39.0 / 3.6).with_slip(0.0, 2f64.to_radians()))
            .forces
            .fy;
        let fy = fy[fy.len() - 1];
        assert!(
            (fy / reference - 1.0).abs() < 0.005,
            "{name}: {fy} vs MF {reference}"
        );
    }
}

#[test]
fn relaxed_mf_lags_a_slip_angle_step_with_sigma_y() {
    let (_, sigma_y) = mf().relaxation_lengths(4000.0, 0.0, 220_000.0);
    let (fy, _) = hub_fy(
        MfRelaxed::new(mf()),
        "speed_kmh = 39.0\naxle_height_m = 0.2927\nslip_angle_deg = [[0.0, 0.0], [0.2, 0.0], [0.2, 1.0]]",
        1.2,
    );
    let (before, after) = (fy[399], fy[fy.len() - 1]);
    let target = before + 0.632 * (after - before);
    let k = (400..fy.len())
        .find(|&i| (fy[i] - target) * (after - before) >= 0.0)
        .unwrap();
    let distance = ((k + 1) as f64 * 5e-4 - 0.2) * 39.0 / 3.6;
    // First-order lag: 63.2 % after one relaxation length (load changes with Fy a little).
    assert!(
        (distance / sigma_y - 1.0).abs() < 0.05,
        "{distance} m vs σy {sigma_y} m"
    );
}

#[test]
fn locked_wheel_sliding_backwards_is_pushed_forwards_by_every_model() {
    // Road at −20 km/h, wheel locked: the tyre slides backwards, friction acts forwards.
    let cfg = "speed_kmh = -20.0\nfz_n = 4000.0\nbrake_torque_nm = [[0.0, 0.0], [0.1, 0.0], [0.1, 3000.0]]";
    fn final_fx<T: Tire>(tire: T, cfg: &str) -> f64 {
        let cfg: RigConfig = toml::from_str(cfg).unwrap();
        let mut rig = Rig::new(tire, cfg, EffectivePlane::level(0.0)).unwrap();
        let i = rig.channels().iter().position(|c| c.name == "fx").unwrap();
        let mut row = vec![0.0; rig.channels().len()];
        for _ in 0..1600 {
            rig.step(5e-4);
        }
        rig.sample(&mut row);
        assert!(rig.is_locked());
        row[i]
    }
    for (name, fx) in [
        ("mf_steady", final_fx(MfSteady::new(mf()), cfg)),
        ("mf_relaxed", final_fx(MfRelaxed::new(mf()), cfg)),
        (
            "rigid_ring",
            final_fx(
                RigidRing::new(mf(), &RingOverrides::default()).unwrap(),
                cfg,
            ),
        ),
    ] {
        assert!(fx > 2000.0, "{name}: Fx {fx} N");
    }
}
