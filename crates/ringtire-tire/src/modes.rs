//! Modal analysis of the rigid-ring tyre: linearise the loaded, rolling tyre on the rig
//! (axle fixed in space, wheel free to spin) by central finite differences of the model's
//! own state derivative, solve the eigenproblem of the Jacobian (faer), and name each
//! oscillatory mode after the motion that carries most of its kinetic energy. The same
//! linearisation splits a simulated response into its modes ([`ModalFilter`]).

use faer::linalg::solvers::DenseSolveCore;
use faer::{Mat, c64};
use ringtire_core::{Channel, OdeState, Vec3};
use serde::Serialize;

use crate::TireError;
use crate::rig::{Rig, RigConfig, Schedule};
use crate::ring::{RigidRing, RingState};
use crate::tire::{EffectivePlane, Tire, TireInput};

/// One eigenmode of the linearised tyre.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// Dominant motion: `in_phase_rotation`, `anti_phase_rotation`, `vertical`,
    /// `camber`, `yaw`, `lateral`, `longitudinal`, else `other`.
    pub name: &'static str,
    /// Damped frequency Im(λ)/2π [Hz].
    pub frequency_hz: f64,
    /// Damping ratio −Re(λ)/|λ| [-].
    pub damping_ratio: f64,
}

/// Jacobian ∂f/∂y at `y0` by central differences with steps `1e-6·(1 + |y_j|)`.
pub fn jacobian(y0: &[f64], mut f: impl FnMut(&[f64], &mut [f64])) -> Mat<f64> {
    let n = y0.len();
    let mut jac = Mat::<f64>::zeros(n, n);
    let (mut yp, mut ym) = (y0.to_vec(), y0.to_vec());
    let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
    for j in 0..n {
        let eps = 1e-6 * (1.0 + y0[j].abs());
        yp[j] = y0[j] + eps;
        ym[j] = y0[j] - eps;
        f(&yp, &mut fp);
        f(&ym, &mut fm);
        for i in 0..n {
            jac[(i, j)] = (fp[i] - fm[i]) / (2.0 * eps);
        }
        yp[j] = y0[j];
        ym[j] = y0[j];
    }
    jac
}

/// Kinetic-energy weights of the motions a mode can be named after, from an eigenvector
/// (complex amplitudes) of the belt velocities (in C), belt rates and rim spin.
struct Motion {
    longitudinal: f64,
    lateral: f64,
    vertical: f64,
    camber: f64,
    yaw: f64,
    rotation: f64,
    /// Re(belt spin · conj(rim spin)) > 0: belt and rim turn together.
    in_phase: bool,
}

impl Motion {
    /// The belt velocity (index in the packed [`RingState`]) that carries the largest
    /// share of the energy, and its unit.
    fn carrier(&self) -> (usize, &'static str) {
        let (_, index, unit) = [
            (self.longitudinal, BELT_VELOCITY, "m/s"),
            (self.lateral, BELT_VELOCITY + 1, "m/s"),
            (self.vertical, BELT_VELOCITY + 2, "m/s"),
            (self.camber, BELT_RATE, "rad/s"),
            (self.yaw, BELT_RATE + 2, "rad/s"),
            (self.rotation, BELT_RATE + 1, "rad/s"),
        ]
        .into_iter()
        .fold((f64::NEG_INFINITY, BELT_RATE + 1, "rad/s"), |acc, c| {
            if c.0 > acc.0 { c } else { acc }
        });
        (index, unit)
    }

    fn name(&self) -> &'static str {
        let candidates = [
            (self.longitudinal, "longitudinal"),
            (self.lateral, "lateral"),
            (self.vertical, "vertical"),
            (self.camber, "camber"),
            (self.yaw, "yaw"),
            (self.rotation, "rotation"),
        ];
        let total: f64 = candidates.iter().map(|c| c.0).sum();
        let (best, name) = candidates
            .iter()
            .copied()
            .fold((0.0, "other"), |acc, c| if c.0 > acc.0 { c } else { acc });
        if total <= 0.0 || best < 0.3 * total {
            "other"
        } else if name == "rotation" {
            if self.in_phase {
                "in_phase_rotation"
            } else {
                "anti_phase_rotation"
            }
        } else {
            name
        }
    }
}

/// The eigen-decomposition of `jac`.
fn eigen(jac: &Mat<f64>) -> Result<faer::linalg::solvers::Eigen<f64>, TireError> {
    jac.eigen().map_err(|e| TireError::Config {
        key: "modes".into(),
        message: format!("eigen-decomposition failed: {e:?}"),
    })
}

/// The oscillatory eigenpairs of `evd` (Im λ > 0 and above 1 Hz), sorted by frequency:
/// each mode, named by `motion(eigenvector)`, with its eigenvector's column.
fn oscillatory(
    evd: &faer::linalg::solvers::Eigen<f64>,
    motion: impl Fn(&dyn Fn(usize) -> (f64, f64)) -> Motion,
) -> Vec<(Mode, usize, Motion)> {
    let s = evd.S().column_vector();
    let u = evd.U();
    let mut modes = Vec::new();
    for k in 0..s.nrows() {
        let lambda = s[k];
        let (re, im) = (lambda.re, lambda.im);
        let magnitude = (re * re + im * im).sqrt();
        let f = im / std::f64::consts::TAU;
        if im <= 0.0 || f < 1.0 || im < 1e-6 * magnitude {
            continue;
        }
        let component = |i: usize| {
            let c = u[(i, k)];
            (c.re, c.im)
        };
        let m = motion(&component);
        let mode = Mode {
            name: m.name(),
            frequency_hz: f,
            damping_ratio: -re / magnitude,
        };
        modes.push((mode, k, m));
    }
    modes.sort_by(|a, b| a.0.frequency_hz.total_cmp(&b.0.frequency_hz));
    modes
}

/// Modes of a linear system `jac`, named by `motion(eigenvector)`; only oscillatory modes
/// (Im λ > 0 and above 1 Hz) are returned, sorted by frequency.
fn modes_of(
    jac: &Mat<f64>,
    motion: impl Fn(&dyn Fn(usize) -> (f64, f64)) -> Motion,
) -> Result<Vec<Mode>, TireError> {
    let evd = eigen(jac)?;
    Ok(oscillatory(&evd, motion)
        .into_iter()
        .map(|(mode, _, _)| mode)
        .collect())
}

fn energy(weight: f64, c: (f64, f64)) -> f64 {
    weight * (c.0 * c.0 + c.1 * c.1)
}

/// Index of the first belt velocity and belt rate entries in the packed [`RingState`].
const BELT_VELOCITY: usize = 3;
const BELT_RATE: usize = 9;

/// Energy split of a ring eigenvector with the road contact `r` below the belt centre:
/// a belt that rolls or tilts about its contact point is rotating (in-plane) or
/// cambering (out-of-plane); a contact point that moves is translating. So the
/// translational weights use the contact point's velocity (v_x − r·ω_y, v_y + r·ω_x)
/// and the rotational ones the inertia about the contact point (I + m r²).
/// `rim` is the index of the rim spin (None when the rim is held).
fn ring_motion(
    c: &dyn Fn(usize) -> (f64, f64),
    p: &crate::RingParams,
    r: f64,
    rim: Option<(usize, f64)>,
) -> Motion {
    let (m, ix, iy) = (p.belt_mass, p.belt_ixx, p.belt_iyy);
    let (vx, vy, vz) = (c(BELT_VELOCITY), c(BELT_VELOCITY + 1), c(BELT_VELOCITY + 2));
    let (wx, wy, wz) = (c(BELT_RATE), c(BELT_RATE + 1), c(BELT_RATE + 2));
    let contact_x = (vx.0 - r * wy.0, vx.1 - r * wy.1);
    let contact_y = (vy.0 + r * wx.0, vy.1 + r * wx.1);
    let (rim_energy, in_phase) = match rim {
        Some((i, inertia)) => {
            let w = c(i);
            (energy(inertia, w), wy.0 * w.0 + wy.1 * w.1 > 0.0)
        }
        None => (0.0, false),
    };
    Motion {
        longitudinal: energy(m, contact_x),
        lateral: energy(m, contact_y),
        vertical: energy(m, vz),
        camber: energy(ix + m * r * r, wx),
        yaw: energy(ix, wz),
        rotation: energy(iy + m * r * r, wy) + rim_energy,
        in_phase,
    }
}

/// The tyre rolling steadily on the rig, linearised over its tyre states and rim spin
/// (the axle held where it is): the state it was taken at, the Jacobian, and what names
/// its modes.
struct Linearised {
    y0: Vec<f64>,
    jac: Mat<f64>,
    params: crate::RingParams,
    /// Height of the belt centre above the contact point [m].
    contact_radius: f64,
    /// Spin inertia of the rim with the tyre's rim share [kg m²].
    rim_inertia: f64,
}

impl Linearised {
    /// Linearise `held` (settled in steady rolling; axle states frozen).
    fn of(held: &Rig<RigidRing>) -> Self {
        let n = RingState::LEN;
        let y_all = held.packed_state().to_vec();
        // Modal states: the tyre's and the rim spin (axle height and travel excluded).
        let y0: Vec<f64> = y_all[..=n].to_vec();
        let mut full = y_all.clone();
        let mut dfull = vec![0.0; y_all.len()];
        let jac = jacobian(&y0, |y, dy| {
            full[..=n].copy_from_slice(y);
            held.derivative_of(&full, &mut dfull);
            dy.copy_from_slice(&dfull[..=n]);
        });
        Self {
            y0,
            jac,
            params: *held.tire().params(),
            contact_radius: held.output().contact.rl - held.output().belt_deflection[2],
            rim_inertia: held.spin_inertia(),
        }
    }

    fn motion(&self, c: &dyn Fn(usize) -> (f64, f64)) -> Motion {
        let rim = Some((RingState::LEN, self.rim_inertia));
        ring_motion(c, &self.params, self.contact_radius, rim)
    }
}

/// Modes of the loaded tyre rolling at `speed_kmh` under `fz_n` on the rig: the axle is
/// held at the height that carries `fz_n` in steady free rolling, the rim spins freely
/// with the rig's default rim inertia (0.2 kg m² plus the tyre's rim share).
pub fn rolling_modes(tire: RigidRing, fz_n: f64, speed_kmh: f64) -> Result<Vec<Mode>, TireError> {
    if !(fz_n.is_finite() && fz_n > 0.0) {
        return Err(TireError::Config {
            key: "fz_n".into(),
            message: format!("load must be positive, got {fz_n}"),
        });
    }
    if !speed_kmh.is_finite() {
        return Err(TireError::Config {
            key: "speed_kmh".into(),
            message: "speed must be finite".into(),
        });
    }
    let plane = EffectivePlane::level(0.0);
    // Settle in steady free rolling under the load, then fix the axle at that height.
    let loaded: RigConfig = RigConfig {
        fz_n: Some(Schedule::Constant(fz_n)),
        ..RigConfig::at_speed(speed_kmh)
    };
    let mut rig = Rig::new(tire.clone(), loaded, plane)?;
    settle(&mut rig, 1.5);
    let height = rig.wheel_centre().z;
    let fixed = RigConfig {
        axle_height_m: Some(Schedule::Constant(height)),
        ..RigConfig::at_speed(speed_kmh)
    };
    let mut held = Rig::new(tire, fixed, plane)?;
    held.set_packed_state(rig.packed_state());
    settle(&mut held, 1.0);
    let lin = Linearised::of(&held);
    modes_of(&lin.jac, |c| lin.motion(c))
}

/// The oscillatory modes of the tyre rolling on the rig, as channels of a run: modal
/// filtering of the response with the left eigenvectors of the linearisation at the steady
/// rolling state of the run's start (`W = U⁻¹`, so that y − y0 = Σ_k u_k·q_k with
/// q_k = w_k·(y − y0) over every eigenpair). The channel of a mode, `mode.<name>`, is the
/// mode's share of the belt velocity that names it (belt yaw rate for `yaw`, belt spin for
/// the rotations, vertical belt velocity for `vertical`): 2·Re(u_ik·q_k) for the mode and
/// its complex conjugate together. A mode the hub forces hide under a neighbour's peak
/// (the heavily damped yaw mode next to camber, docs/validation/enveloping.md) keeps its
/// own resonance in its coordinate.
#[derive(Debug, Clone)]
pub struct ModalFilter {
    /// Tyre states and rim spin at the linearisation point.
    y0: Vec<f64>,
    channels: Vec<ModalChannel>,
}

#[derive(Debug, Clone)]
struct ModalChannel {
    mode: Mode,
    channel: Channel,
    /// Re(2·u_ik·w_kj) over j, w_k row k of U⁻¹: the mode pair's share of belt velocity
    /// i per unit deviation of state j (the deviation is real).
    weights: Vec<f64>,
}

/// Settling time on the flat road before the linearisation [s], at 0.5 ms steps: the
/// slowest tyre transient (relaxation over σ at the rig speed, the axle bounce) has died.
const SETTLE_S: f64 = 1.0;

/// The rig of `config` with every schedule held at its t = 0 value, settled for
/// [`SETTLE_S`] on the flat road at 0.5 ms steps: the state [`ModalFilter`] linearises at.
fn settled_at_start(tire: RigidRing, config: &RigConfig) -> Result<Rig<RigidRing>, TireError> {
    let mut rig = Rig::new(tire, config.frozen_at(0.0), EffectivePlane::level(0.0))?;
    settle(&mut rig, SETTLE_S);
    Ok(rig)
}

/// Run `rig` for `seconds` [s] at 0.5 ms steps (its inputs held).
fn settle(rig: &mut Rig<RigidRing>, seconds: f64) {
    let h = 5e-4;
    for _ in 0..(seconds / h).round() as usize {
        rig.step(h);
    }
}

impl ModalFilter {
    /// Linearise `tire` on the rig of `config` at its start: every schedule held at its
    /// value at t = 0, settled for 1 s on the flat road, axle held where it settled.
    pub fn at_start(tire: RigidRing, config: &RigConfig) -> Result<Self, TireError> {
        let rig = settled_at_start(tire, config)?;
        let lin = Linearised::of(&rig);
        let evd = eigen(&lin.jac)?;
        let left = evd.U().partial_piv_lu().inverse();
        let n = lin.y0.len();
        if (0..n)
            .any(|i| (0..n).any(|j| !(left[(i, j)].re.is_finite() && left[(i, j)].im.is_finite())))
        {
            return Err(TireError::Config {
                key: "modes".into(),
                message: "the linearisation has no complete set of eigenvectors here \
                          (repeated eigenvalues): modal coordinates are not defined"
                    .into(),
            });
        }
        let mut channels: Vec<ModalChannel> = Vec::new();
        for (mode, k, motion) in oscillatory(&evd, |c| lin.motion(c)) {
            let (i, unit) = motion.carrier();
            let repeats = channels.iter().filter(|c| c.mode.name == mode.name).count();
            let name = match repeats {
                0 => format!("mode.{}", mode.name),
                r => format!("mode.{}_{}", mode.name, r + 1),
            };
            let gain = evd.U()[(i, k)] * c64::new(2.0, 0.0);
            channels.push(ModalChannel {
                mode,
                channel: Channel::new(name, unit),
                weights: (0..n).map(|j| (gain * left[(k, j)]).re).collect(),
            });
        }
        Ok(Self {
            y0: lin.y0,
            channels,
        })
    }

    /// The modes, in the order of [`Self::channels`].
    pub fn modes(&self) -> impl Iterator<Item = &Mode> {
        self.channels.iter().map(|c| &c.mode)
    }

    /// One channel per mode, `mode.<name>` (a repeated name gets `_2`, `_3`, …).
    pub fn channels(&self) -> impl Iterator<Item = Channel> + '_ {
        self.channels.iter().map(|c| c.channel.clone())
    }

    /// Each mode's share of its belt velocity in the rig's packed state `y` (which starts
    /// with the tyre states and the rim spin), into `out` (one value per channel).
    pub fn sample(&self, y: &[f64], out: &mut [f64]) {
        for (c, o) in self.channels.iter().zip(out.iter_mut()) {
            *o = c
                .weights
                .iter()
                .zip(y.iter().zip(&self.y0))
                .map(|(w, (y, y0))| w * (y - y0))
                .sum();
        }
    }
}

/// Modes of the belt alone: tyre off the road, rim held fixed in space but spinning at
/// `omega_rim` [rad/s]. At rest, with the FREQ_* reading of `docs/rigid-ring.md`, these
/// are the .tir's FREQ_* (damped by DAMP_*); spinning, the camber and yaw modes split
/// into the gyroscopic whirl pair.
pub fn held_rim_modes(tire: &RigidRing, omega_rim: f64) -> Result<Vec<Mode>, TireError> {
    let input = TireInput {
        omega_rim,
        ..TireInput::at_rest(Vec3::new(0.0, 0.0, 10.0))
    };
    let s0 = tire.initial_state(&input);
    let mut y0 = vec![0.0; RingState::LEN];
    s0.pack(&mut y0);
    // Only the belt's 12 states: the contact and slip states decay on their own.
    let belt = 12;
    let jac = jacobian(&y0[..belt], |y, dy| {
        let mut full = y0.clone();
        full[..belt].copy_from_slice(y);
        let (ds, _) = tire.evaluate(&RingState::unpack(&full), &input);
        let mut d = vec![0.0; RingState::LEN];
        ds.pack(&mut d);
        dy.copy_from_slice(&d[..belt]);
    });
    modes_of(&jac, |c| ring_motion(c, tire.params(), 0.0, None))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::RingParams;
    use crate::rig::RigConfig;
    use crate::ring::RingOverrides;
    use ringtire_mf::MagicFormula;

    const TIR: &str = "../../data/tir/TNO_car205_60R15.tir";
    /// Contact relaxation length fixed so that the patch-yaw relaxation time σc/V is known.
    const SIGMA_C: f64 = 0.066;

    /// Which yaw dampers stay on.
    #[derive(Clone, Copy)]
    struct Dampers {
        sidewall: bool,
        residual: bool,
    }

    const NO_DAMPER: Dampers = Dampers {
        sidewall: false,
        residual: false,
    };
    const SIDEWALL_ONLY: Dampers = Dampers {
        sidewall: true,
        residual: false,
    };
    const RESIDUAL_ONLY: Dampers = Dampers {
        sidewall: false,
        residual: true,
    };
    const BOTH_DAMPERS: Dampers = Dampers {
        sidewall: true,
        residual: true,
    };

    /// The rolling yaw mode at 4000 N with the chosen yaw dampers; the camber damper is
    /// off whenever the sidewall yaw damper is (one DAMP_YAW feeds both).
    fn yaw_mode(on: Dampers, speed_kmh: f64) -> (Mode, RingParams) {
        let off = |keep: bool| if keep { None } else { Some(0.0) };
        let ov = RingOverrides {
            contact_relaxation_length_m: Some(SIGMA_C),
            k_bpsi_nmsprad: off(on.sidewall),
            k_bgamma_nmsprad: off(on.sidewall),
            // k_rψ must stay positive (it divides the off-ground decay): 1e-9 is nil.
            k_rpsi_nmsprad: if on.residual { None } else { Some(1e-9) },
            ..RingOverrides::default()
        };
        let tire = RigidRing::new(MagicFormula::from_file(TIR.as_ref()).unwrap(), &ov).unwrap();
        let p = *tire.params();
        let modes = rolling_modes(tire, 4000.0, speed_kmh).unwrap();
        let yaw = modes
            .into_iter()
            .find(|m| m.name == "yaw")
            .expect("a yaw mode");
        (yaw, p)
    }

    /// A free vibration in one mode shows in that mode's channel only: the tyre rolling at
    /// 39 km/h (axle held at the height of 4000 N) is pushed along the real part of a
    /// mode's eigenvector (small: the response stays linear) and left to ring on the flat
    /// road. The mode's channel oscillates at the mode's damped frequency (zero crossings,
    /// 1 %) and decays at its damping (log decrement over the record, 5 %); every other
    /// channel stays below 1 % of it.
    #[test]
    fn modal_filter_isolates_a_free_vibration_mode() {
        let tire = RigidRing::new(
            MagicFormula::from_file(TIR.as_ref()).unwrap(),
            &RingOverrides::default(),
        )
        .unwrap();
        let config: RigConfig =
            toml::from_str("speed_kmh = 39.0\naxle_height_m = 0.292748").unwrap();
        let filter = ModalFilter::at_start(tire.clone(), &config).unwrap();
        let names: Vec<String> = filter.channels().map(|c| c.name).collect();
        for target in ["mode.yaw", "mode.camber", "mode.vertical"] {
            // The state the filter linearised at.
            let mut rig = settled_at_start(tire.clone(), &config).unwrap();
            assert_eq!(&rig.packed_state()[..filter.y0.len()], &filter.y0[..]);
            let lin = Linearised::of(&rig);
            let evd = eigen(&lin.jac).unwrap();
            let modes = oscillatory(&evd, |c| lin.motion(c));
            let (mode, k, _) = modes
                .iter()
                .find(|(m, _, _)| format!("mode.{}", m.name) == target)
                .unwrap();
            let u = evd.U();
            let scale = (0..lin.y0.len())
                .map(|i| u[(i, *k)].norm())
                .fold(0.0, f64::max);
            let mut y = rig.packed_state().to_vec();
            for (i, yi) in y.iter_mut().enumerate().take(lin.y0.len()) {
                *yi += 1e-4 * u[(i, *k)].re / scale;
            }
            rig.set_packed_state(&y);
            let h = 1e-4;
            let mut samples = vec![vec![0.0; names.len()]];
            filter.sample(rig.packed_state(), &mut samples[0]);
            for _ in 0..1000 {
                rig.step(h);
                let mut row = vec![0.0; names.len()];
                filter.sample(rig.packed_state(), &mut row);
                samples.push(row);
            }
            let j = names.iter().position(|n| n == target).unwrap();
            println!("{target}: {mode:?}");
            let own: Vec<f64> = samples.iter().map(|r| r[j]).collect();
            let peak = own.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            for (i, name) in names.iter().enumerate().filter(|(i, _)| *i != j) {
                let other = samples.iter().fold(0.0f64, |a, r| a.max(r[i].abs()));
                println!("  {name}: {:.2e} of it", other / peak);
                assert!(
                    other < 0.01 * peak,
                    "{target}: {name} {other:e} against {peak:e}"
                );
            }
            // Upward zero crossings (interpolated) give the period; the envelope over
            // whole periods gives the decay rate ζω_n = −Re λ.
            let ups: Vec<f64> = own
                .windows(2)
                .enumerate()
                .filter(|(_, w)| w[0] < 0.0 && w[1] >= 0.0)
                .map(|(i, w)| h * (i as f64 + w[0] / (w[0] - w[1])))
                .collect();
            let periods = (ups.len() - 1) as f64;
            let f = periods / (ups[ups.len() - 1] - ups[0]);
            assert!(
                (f / mode.frequency_hz - 1.0).abs() < 0.01,
                "{target}: {f} Hz vs {mode:?}"
            );
            let amplitude = |t: f64| {
                let i = (t / h) as usize;
                let span = (1.0 / (f * h)) as usize;
                own[i..i + span].iter().fold(0.0f64, |a, v| a.max(v.abs()))
            };
            let (t0, t1) = (ups[0], ups[ups.len() - 2]);
            let rate = (amplitude(t0) / amplitude(t1)).ln() / (t1 - t0);
            let omega_d = std::f64::consts::TAU * mode.frequency_hz;
            let zeta = mode.damping_ratio;
            let expected = zeta * omega_d / (1.0 - zeta * zeta).sqrt();
            println!("  {f:.3} Hz, decay {rate:.2} 1/s against {expected:.2}");
            assert!(
                (rate / expected - 1.0).abs() < 0.05,
                "{target}: decay {rate} vs {expected}"
            );
        }
    }

    /// ζ ≈ 0.15 of the rolling yaw mode (docs/validation/enveloping.md §3) is the sum of
    /// three dampers, each checked against its one-degree-of-freedom value on the loaded
    /// yaw stiffness K = c_bψ + c_rψ (the patch adheres in yaw at walking pace):
    /// the sidewall DAMP_YAW damper k_bψ, the residual DAMP_RESIDUAL·c_rψ damper, and the
    /// relaxation of the patch yaw over σc when rolling (c_rψ in series with a dashpot of
    /// time constant τ = σc/V, a Maxwell element).
    #[test]
    fn rolling_yaw_damping_is_sidewall_residual_and_patch_relaxation() {
        let (bare_slow, p) = yaw_mode(NO_DAMPER, 2.0);
        let k_yaw = p.c_bpsi + p.c_rpsi;
        let one_dof = |k: f64| k / (2.0 * (k_yaw * p.belt_ixx).sqrt());
        assert!(bare_slow.damping_ratio < 0.005, "{bare_slow:?}");

        let (sidewall, with_sidewall) = yaw_mode(SIDEWALL_ONLY, 2.0);
        let (residual, with_residual) = yaw_mode(RESIDUAL_ONLY, 2.0);
        let d_sidewall = sidewall.damping_ratio - bare_slow.damping_ratio;
        let d_residual = residual.damping_ratio - bare_slow.damping_ratio;
        println!("2 km/h: bare {bare_slow:?}, +k_bψ {d_sidewall:.4}, +k_rψ {d_residual:.4}");
        assert!((d_sidewall / one_dof(with_sidewall.k_bpsi) - 1.0).abs() < 0.05);
        assert!((d_residual / one_dof(with_residual.k_rpsi) - 1.0).abs() < 0.05);

        // Rolling at the seed's 39 km/h with no yaw damper: the patch yaw relaxation alone.
        let v = 39.0 / 3.6;
        let (bare, _) = yaw_mode(NO_DAMPER, 39.0);
        let x = std::f64::consts::TAU * bare.frequency_hz * SIGMA_C / v; // ωτ
        let k_eff = p.c_bpsi + p.c_rpsi * x * x / (1.0 + x * x);
        let maxwell = p.c_rpsi * x / (1.0 + x * x) / (2.0 * k_eff);
        println!("39 km/h: bare {bare:?}, Maxwell estimate {maxwell:.4}");
        assert!((bare.damping_ratio / maxwell - 1.0).abs() < 0.05);

        // All on: the three contributions add up to the whole (no other yaw damping).
        let (full, _) = yaw_mode(BOTH_DAMPERS, 39.0);
        let (sidewall, _) = yaw_mode(SIDEWALL_ONLY, 39.0);
        let (residual, _) = yaw_mode(RESIDUAL_ONLY, 39.0);
        let sum = sidewall.damping_ratio + residual.damping_ratio - bare.damping_ratio;
        println!("39 km/h: full {full:?}, sum of parts {sum:.4}");
        assert!((full.damping_ratio - sum).abs() < 0.005);
    }
}
