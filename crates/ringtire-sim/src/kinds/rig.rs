//! The fixed-axle tire rig (`[rig]`, `ringtire_tire::Rig`) as an [`Experiment`]: in each
//! step the road contact turns the road under the wheel into the effective plane at the
//! wheel's positions at RK4's stage times (`Rig::step_on`).

use ringtire_core::{Channel, OdeState};
use ringtire_road::AnyRoad;
use ringtire_tire::envelope::{RoadContact, WheelPose};
use ringtire_tire::modes::ModalFilter;
use ringtire_tire::{EffectivePlane, Rig, RigConfig, Tire};
use serde_json::json;

use crate::analysis::metrics::{peak_to_peak, rms};
use crate::error::{ModelError, SimError};
use crate::experiment::Experiment;
use crate::output::summary::Metrics;
use crate::pipeline::{KindMetrics, Setup};
use crate::recording::Recording;
use crate::scenario::Scenario;

/// Channels of the rig's own state after the tire's (see `ringtire_tire::rig`).
const RIG_STATE_NAMES: [&str; 4] = ["rig.omega", "rig.axle_z", "rig.axle_vz", "rig.travel"];

/// Channels drawn by default.
const TIME_CHANNELS: [&str; 6] = ["fx", "fy", "fz", "mx", "mz", "omega"];

/// The rig, its road and contact.
struct RigExperiment<T: Tire> {
    rig: Rig<T>,
    road: AnyRoad,
    contact: RoadContact,
    /// The rolling tire's modal coordinates (`[tire] modal_coordinates`), recorded last.
    modal: Option<ModalFilter>,
    state_names: Vec<String>,
    warnings: Vec<String>,
}

impl<T: Tire> RigExperiment<T> {
    /// Put the effective plane under the wheel's current position (for the first sample).
    fn place_plane(&mut self) {
        let c = self.rig.output().contact;
        let pose = WheelPose::of(&self.rig.input());
        let plane = self.contact.plane(&self.road, &pose, c.a, c.b);
        self.rig.set_plane(plane);
    }
}

impl<T: Tire> Experiment for RigExperiment<T> {
    fn channels(&self) -> Vec<Channel> {
        let mut c = self.rig.channels();
        c.extend([
            Channel::new("road.height", "m"),
            Channel::new("road.beta_y", "rad"),
            Channel::new("road.beta_x", "rad"),
        ]);
        c.extend(self.modal.iter().flat_map(|m| m.channels()));
        c
    }

    fn time(&self) -> f64 {
        self.rig.time()
    }

    fn step(&mut self, h: f64) -> Result<(), ModelError> {
        if self.rig.step_on(&mut self.contact, &self.road, h) {
            Ok(())
        } else {
            Err(format!(
                "the rig state became non-finite: the integration diverged; a step shorter \
                 than {h} s helps where the tire's fast states outrun it (docs/rigid-ring.md \
                 §5)"
            )
            .into())
        }
    }

    fn sample(&mut self, out: &mut [f64]) {
        let modal = self.modal.as_ref().map_or(0, |m| m.modes().count());
        let (out, modes) = out.split_at_mut(out.len() - modal);
        let n = out.len() - 3;
        self.rig.sample(&mut out[..n]);
        let plane = self.rig.plane();
        let nz = plane.n_R_E;
        out[n] = plane.p_ER_E.z;
        // Slopes of the plane z = tan βy·x + tan βx·y, normal ∝ (−tan βy, −tan βx, 1):
        // βy rises forward (−n_x/n_z), βx rises to the left (−n_y/n_z).
        out[n + 1] = (-nz.x / nz.z).atan();
        out[n + 2] = (-nz.y / nz.z).atan();
        if let Some(m) = &self.modal {
            m.sample(self.rig.packed_state(), modes);
        }
    }

    fn non_finite_state(&self) -> Option<String> {
        self.rig
            .packed_state()
            .iter()
            .position(|v| !v.is_finite())
            .map(|i| {
                self.state_names
                    .get(i)
                    .cloned()
                    .unwrap_or_else(|| format!("rig.state[{i}]"))
            })
    }

    fn warnings(&self) -> Vec<String> {
        self.warnings
            .iter()
            .cloned()
            .chain(self.rig.warnings())
            .collect()
    }
}

/// Build the rig experiment of `scenario` with `tire` on `road`, recording `modal`'s
/// channels if given.
pub fn build<T: Tire + 'static>(
    scenario: &Scenario,
    tire: T,
    road: AnyRoad,
    contact: RoadContact,
    modal: Option<ModalFilter>,
    warnings: Vec<String>,
) -> Result<Setup, SimError> {
    let config: RigConfig = scenario.required_table("rig")?;
    let rig = Rig::new(tire, config, EffectivePlane::level(0.0))
        .map_err(|e| scenario.invalid("rig", e.to_string()))?;
    let mut state_names = Vec::new();
    let mut layout = Vec::new();
    T::State::layout("tire", &mut layout);
    state_names.extend(layout.into_iter().map(|c| c.name));
    state_names.extend(RIG_STATE_NAMES.iter().map(|s| s.to_string()));
    let mut exp = RigExperiment {
        rig,
        road,
        contact,
        modal,
        state_names,
        warnings,
    };
    exp.place_plane();
    let delta = scenario.analysis.baseline.is_some();
    let time_channels = TIME_CHANNELS
        .iter()
        .map(|c| {
            if delta {
                format!("delta.{c}")
            } else {
                c.to_string()
            }
        })
        .collect();
    Ok(Setup {
        experiment: Box::new(exp),
        time_channels,
        loops: vec![["kappa".into(), "fx".into()], ["alpha".into(), "fy".into()]],
        metrics: rig_metrics(),
    })
}

/// Means of the hub wrench and slips; for a run with a baseline, the amplitude ratio
/// ΔFx/ΔFy the seed paper discusses (peak-to-peak and RMS).
fn rig_metrics() -> KindMetrics {
    Box::new(|rec: &Recording, first: usize| {
        let mut m = Metrics::new();
        let mut means = Metrics::new();
        for name in [
            "fx", "fy", "fz", "mx", "my", "mz", "omega", "kappa", "alpha",
        ] {
            if let Some((x, _)) = rec.get(name) {
                let x = &x[first..];
                means.insert(
                    name.to_string(),
                    json!(x.iter().sum::<f64>() / x.len().max(1) as f64),
                );
            }
        }
        m.insert("mean".to_string(), serde_json::Value::Object(means));
        if let (Some((dfx, _)), Some((dfy, _))) = (rec.get("delta.fx"), rec.get("delta.fy")) {
            let (dfx, dfy) = (&dfx[first..], &dfy[first..]);
            if peak_to_peak(dfy) > 0.0 {
                m.insert(
                    "delta_fx_over_delta_fy_p2p".to_string(),
                    json!(peak_to_peak(dfx) / peak_to_peak(dfy)),
                );
            }
            if rms(dfy) > 0.0 {
                m.insert(
                    "delta_fx_over_delta_fy_rms".to_string(),
                    json!(rms(dfx) / rms(dfy)),
                );
            }
        }
        m
    })
}
