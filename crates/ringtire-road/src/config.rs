//! Road descriptions in TOML (`[road]` in a scenario, or a road file on its own) and
//! their construction into an [`AnyRoad`].
//!
//! Every key carries its unit; unknown keys are errors. Paths are relative to the
//! directory of the file that names them.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::error::{finite, positive};
use crate::iso8608::{Iso8608, TrackCoherence, class_gd_n0};
use crate::obstacle::{Edge, Lateral, Obstacle, Section};
use crate::profile::TrackProfile;
use crate::{AnyRoad, CrgRoad, Flat, Layers, RoadError};

/// A road, as described in TOML. The `kind` key selects the variant.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum RoadConfig {
    /// A flat, level road.
    Flat {
        /// Surface height [m].
        #[serde(default)]
        height_m: f64,
        /// Friction scale [-] (1 = as measured).
        #[serde(default = "one")]
        friction: f64,
    },
    /// A cleat (a raised bar) on a level road at z = 0.
    Cleat(ObstacleConfig),
    /// A pothole on a level road at z = 0.
    Pothole(ObstacleConfig),
    /// A step up or down on a level road at z = 0.
    Step(ObstacleConfig),
    /// Left and right wheel-track profiles from a CSV file `x_m,z_left_m,z_right_m`.
    Profile {
        /// The CSV file (relative to the file naming it).
        file: PathBuf,
        /// Distance between the left and right track centres [m].
        track_width_m: f64,
        /// Shift of the file's x: road x = file x + `x_offset_m` [m].
        #[serde(default)]
        x_offset_m: f64,
        /// Friction scale [-].
        #[serde(default = "one")]
        friction: f64,
    },
    /// An ISO 8608 random road (two tracks).
    Iso8608(Iso8608Config),
    /// An ASAM OpenCRG file, evaluated as the official library does with its defaults.
    Crg {
        /// The .crg file (relative to the file naming it).
        file: PathBuf,
        /// Friction scale [-].
        #[serde(default = "one")]
        friction: f64,
    },
    /// Several roads whose heights add (friction multiplies), e.g. a base road and cleats.
    Layers {
        /// The layers, each a road table with its own `kind`.
        layers: Vec<RoadConfig>,
    },
}

fn one() -> f64 {
    1.0
}

/// Edge shape of an obstacle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EdgeKind {
    /// Vertical walls, sharp corners.
    #[default]
    Sharp,
    /// Convex corners rounded with `edge_radius_m`.
    Rounded,
    /// Straight ramps of `ramp_length_m` (trapezoid).
    Ramped,
}

/// Which wheel track(s) an obstacle lies on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Track {
    /// The whole road width.
    #[default]
    All,
    /// The left track, centred at y = +track_width_m/2.
    Left,
    /// The right track, centred at y = −track_width_m/2.
    Right,
    /// Both tracks (and not between them).
    Both,
}

/// A cleat, pothole or step (see [`crate::obstacle`] for the geometry).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObstacleConfig {
    /// Height [m] of a cleat (> 0 raised, < 0 a groove) or step (> 0 up, < 0 down).
    pub height_m: Option<f64>,
    /// Depth [m] of a pothole (> 0).
    pub depth_m: Option<f64>,
    /// Length across the obstacle, along its normal [m] (cleat, pothole).
    pub length_m: Option<f64>,
    /// Position of the leading edge where it crosses y = `y_m` [m].
    #[serde(default)]
    pub x_m: f64,
    /// Lateral position of the reference point [m].
    #[serde(default)]
    pub y_m: f64,
    /// Angle between the edge and the axle [deg]; 0 = perpendicular to travel, > 0 the left
    /// end comes first.
    #[serde(default)]
    pub angle_deg: f64,
    /// Edge shape.
    #[serde(default)]
    pub edge: EdgeKind,
    /// Corner radius for `edge = "rounded"` [m].
    pub edge_radius_m: Option<f64>,
    /// Ramp length along the normal for `edge = "ramped"` [m].
    pub ramp_length_m: Option<f64>,
    /// Which wheel track(s).
    #[serde(default)]
    pub track: Track,
    /// Distance between the left and right track centres [m] (default 1.5).
    pub track_width_m: Option<f64>,
    /// Width of each track band [m] (default 0.6).
    pub track_band_m: Option<f64>,
}

/// Named ISO 8608 parameter sets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Iso8608Preset {
    /// Class C at its geometric mean, w = 2, 0.01–10 cycles/m (see [`Iso8608::bad_asphalt`]).
    BadAsphalt,
}

/// Left/right model of an ISO 8608 road.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LateralModel {
    /// Coherence of an isotropic surface (long waves shared, short ones independent).
    #[default]
    Isotropic,
    /// The same coherence `lr_coherence` at all wavelengths.
    Constant,
}

/// An ISO 8608 road: give exactly one of `preset`, `class` or `gd_n0_m3`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Iso8608Config {
    /// A named parameter set; other keys override it.
    pub preset: Option<Iso8608Preset>,
    /// ISO 8608 class "A"…"H" (geometric-mean Gd(n0)).
    pub class: Option<String>,
    /// Gd(n0) at n0 = 0.1 cycles/m [m³].
    pub gd_n0_m3: Option<f64>,
    /// Waviness w [-] (default 2).
    pub waviness: Option<f64>,
    /// Lowest spatial frequency [cycles/m] (default 0.01).
    pub n_min_cycles_per_m: Option<f64>,
    /// Highest spatial frequency [cycles/m] (default 10).
    pub n_max_cycles_per_m: Option<f64>,
    /// Generated length; the road repeats after it [m] (default 500).
    pub length_m: Option<f64>,
    /// Grid spacing [m] (default 0.01).
    pub dx_m: Option<f64>,
    /// Distance between the left and right track centres [m] (default 1.5).
    pub track_width_m: Option<f64>,
    /// x of the first grid point [m] (default 0).
    pub x_start_m: Option<f64>,
    /// Random seed (default 0): the same seed gives the same road.
    #[serde(default)]
    pub seed: u64,
    /// Left/right model (default isotropic).
    #[serde(default)]
    pub lr_model: LateralModel,
    /// Coherence for `lr_model = "constant"` [-] (1 identical, 0 independent).
    pub lr_coherence: Option<f64>,
    /// Friction scale [-].
    #[serde(default = "one")]
    pub friction: f64,
}

impl Iso8608Config {
    /// The road parameters, validated.
    pub fn parameters(&self) -> Result<Iso8608, RoadError> {
        let base = Iso8608::bad_asphalt(self.seed);
        let levels = [
            self.preset.is_some(),
            self.class.is_some(),
            self.gd_n0_m3.is_some(),
        ];
        if levels.iter().filter(|&&b| b).count() != 1 {
            return Err(RoadError::invalid(
                "class",
                "give exactly one of preset, class or gd_n0_m3",
            ));
        }
        let gd_n0 = match (&self.class, self.gd_n0_m3) {
            (Some(c), _) => {
                let mut chars = c.chars();
                match (chars.next().and_then(class_gd_n0), chars.next()) {
                    (Some(g), None) => g,
                    _ => {
                        return Err(RoadError::invalid(
                            "class",
                            format!("must be one of A…H, got `{c}`"),
                        ));
                    }
                }
            }
            (None, Some(g)) => positive("gd_n0_m3", g)?,
            (None, None) => base.gd_n0,
        };
        let p = Iso8608 {
            gd_n0,
            waviness: positive("waviness", self.waviness.unwrap_or(base.waviness))?,
            n_min: positive(
                "n_min_cycles_per_m",
                self.n_min_cycles_per_m.unwrap_or(base.n_min),
            )?,
            n_max: positive(
                "n_max_cycles_per_m",
                self.n_max_cycles_per_m.unwrap_or(base.n_max),
            )?,
            length: positive("length_m", self.length_m.unwrap_or(base.length))?,
            dx: positive("dx_m", self.dx_m.unwrap_or(base.dx))?,
            track_width: positive(
                "track_width_m",
                self.track_width_m.unwrap_or(base.track_width),
            )?,
            lateral: match (self.lr_model, self.lr_coherence) {
                (LateralModel::Isotropic, None) => TrackCoherence::Isotropic,
                (LateralModel::Isotropic, Some(_)) => {
                    return Err(RoadError::invalid(
                        "lr_coherence",
                        "needs lr_model = \"constant\"",
                    ));
                }
                (LateralModel::Constant, c) => {
                    let c = c.ok_or_else(|| {
                        RoadError::invalid(
                            "lr_coherence",
                            "is required for lr_model = \"constant\"",
                        )
                    })?;
                    if !(0.0..=1.0).contains(&c) {
                        return Err(RoadError::invalid(
                            "lr_coherence",
                            format!("must be within 0…1, got {c}"),
                        ));
                    }
                    TrackCoherence::Constant(c)
                }
            },
            seed: self.seed,
            x0: finite("x_start_m", self.x_start_m.unwrap_or(base.x0))?,
        };
        if !(0.5..=5.0).contains(&p.waviness) {
            return Err(RoadError::invalid(
                "waviness",
                format!("must be within 0.5…5, got {}", p.waviness),
            ));
        }
        if p.n_min >= p.n_max {
            return Err(RoadError::invalid(
                "n_max_cycles_per_m",
                "must be larger than n_min_cycles_per_m",
            ));
        }
        if p.n_max > 0.5 / p.dx {
            return Err(RoadError::invalid(
                "n_max_cycles_per_m",
                format!("must be ≤ 1/(2·dx_m) = {}", 0.5 / p.dx),
            ));
        }
        if p.length * p.n_min < 1.0 {
            return Err(RoadError::invalid(
                "length_m",
                "must be ≥ 1/n_min_cycles_per_m (the longest wavelength)",
            ));
        }
        if p.length / p.dx > 5.0e7 {
            return Err(RoadError::invalid(
                "dx_m",
                "length_m/dx_m exceeds 5e7 grid points",
            ));
        }
        Ok(p)
    }

    fn build(&self) -> Result<TrackProfile, RoadError> {
        Ok(self
            .parameters()?
            .generate()
            .with_friction(friction_value(self.friction)?))
    }
}

/// Default distance between wheel-track centres [m] (a mid-size car).
pub const DEFAULT_TRACK_WIDTH_M: f64 = 1.5;
/// Default width of an obstacle's track band [m] (wider than a car tire).
pub const DEFAULT_TRACK_BAND_M: f64 = 0.6;

impl RoadConfig {
    /// Parses a road description from TOML text (top-level keys, `kind = ...`).
    pub fn from_toml_str(text: &str, path: &Path) -> Result<Self, RoadError> {
        toml::from_str(text).map_err(|e| {
            let mut message = e.to_string().trim_end().replace('\n', " ");
            // errors found after parsing (unknown or missing keys of a tagged table) carry
            // no position: name the line of the key when it can be found
            if e.span().is_none()
                && let Some(key) = message.split('`').nth(1)
                && let Some(line) = text.lines().position(|l| {
                    l.trim_start()
                        .strip_prefix(key)
                        .is_some_and(|r| r.trim_start().starts_with('='))
                })
            {
                message = format!("line {}: {message}", line + 1);
            }
            RoadError::Toml {
                path: path.to_path_buf(),
                message,
            }
        })
    }

    /// Reads a road description file (TOML, top-level keys, `kind = ...`).
    pub fn from_toml_file(path: &Path) -> Result<Self, RoadError> {
        let text = std::fs::read_to_string(path).map_err(|source| RoadError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_toml_str(&text, path)
    }

    /// Reads a road description file and builds the road (paths relative to the file).
    pub fn load(path: &Path) -> Result<AnyRoad, RoadError> {
        let cfg = Self::from_toml_file(path)?;
        let dir = path.parent().unwrap_or(Path::new("."));
        cfg.build(dir).map_err(|e| match e {
            e @ RoadError::Invalid { .. } => RoadError::InFile {
                path: path.to_path_buf(),
                source: Box::new(e),
            },
            e => e,
        })
    }

    /// Builds the road. `base_dir` resolves relative file paths (the directory of the
    /// file this description came from).
    pub fn build(&self, base_dir: &Path) -> Result<AnyRoad, RoadError> {
        Ok(match self {
            RoadConfig::Flat { height_m, friction } => AnyRoad::Flat(Flat {
                height: finite("height_m", *height_m)?,
                friction: friction_value(*friction)?,
            }),
            RoadConfig::Cleat(c) => AnyRoad::Obstacle(c.build(ObstacleKind::Cleat)?),
            RoadConfig::Pothole(c) => AnyRoad::Obstacle(c.build(ObstacleKind::Pothole)?),
            RoadConfig::Step(c) => AnyRoad::Obstacle(c.build(ObstacleKind::Step)?),
            RoadConfig::Profile {
                file,
                track_width_m,
                x_offset_m,
                friction,
            } => AnyRoad::Profile(
                TrackProfile::from_csv(
                    &resolve(base_dir, file),
                    finite("x_offset_m", *x_offset_m)?,
                    positive("track_width_m", *track_width_m)?,
                )?
                .with_friction(friction_value(*friction)?),
            ),
            RoadConfig::Iso8608(c) => AnyRoad::Profile(c.build()?),
            RoadConfig::Crg { file, friction } => AnyRoad::Crg(Box::new(
                CrgRoad::from_file(&resolve(base_dir, file))?
                    .with_friction(friction_value(*friction)?),
            )),
            RoadConfig::Layers { layers } => {
                if layers.is_empty() {
                    return Err(RoadError::invalid("layers", "needs at least one road"));
                }
                let built = layers
                    .iter()
                    .enumerate()
                    .map(|(i, l)| {
                        l.build(base_dir)
                            .map_err(|e| e.in_key(&format!("layers[{i}]")))
                    })
                    .collect::<Result<Vec<_>, _>>()?;
                AnyRoad::Layers(Layers { layers: built })
            }
        })
    }
}

/// Resolves a path written in a file in `base_dir`.
pub(crate) fn resolve(base_dir: &Path, file: &Path) -> PathBuf {
    if file.is_absolute() {
        file.to_path_buf()
    } else {
        base_dir.join(file)
    }
}

/// Checks a friction scale.
pub(crate) fn friction_value(mu: f64) -> Result<f64, RoadError> {
    if mu.is_finite() && mu >= 0.0 {
        Ok(mu)
    } else {
        Err(RoadError::invalid(
            "friction",
            format!("must be a finite number ≥ 0, got {mu}"),
        ))
    }
}

#[derive(Clone, Copy, PartialEq)]
enum ObstacleKind {
    Cleat,
    Pothole,
    Step,
}

impl ObstacleConfig {
    fn build(&self, kind: ObstacleKind) -> Result<Obstacle, RoadError> {
        let forbid = |key: &str, v: Option<f64>, what: &str| match v {
            Some(_) => Err(RoadError::invalid(key, format!("is not used by {what}"))),
            None => Ok(()),
        };
        let require = |key: &str, v: Option<f64>| {
            v.ok_or_else(|| RoadError::invalid(key, "is required for this kind"))
        };
        let (height, section) = match kind {
            ObstacleKind::Cleat | ObstacleKind::Pothole => {
                let length = positive("length_m", require("length_m", self.length_m)?)?;
                let height = if kind == ObstacleKind::Cleat {
                    forbid("depth_m", self.depth_m, "a cleat (use height_m)")?;
                    finite("height_m", require("height_m", self.height_m)?)?
                } else {
                    forbid("height_m", self.height_m, "a pothole (use depth_m)")?;
                    -positive("depth_m", require("depth_m", self.depth_m)?)?
                };
                (height, Section::Bump { length })
            }
            ObstacleKind::Step => {
                forbid(
                    "depth_m",
                    self.depth_m,
                    "a step (use height_m < 0 for a step down)",
                )?;
                forbid("length_m", self.length_m, "a step")?;
                (
                    finite("height_m", require("height_m", self.height_m)?)?,
                    Section::Step,
                )
            }
        };
        if height == 0.0 {
            return Err(RoadError::invalid("height_m", "must not be 0"));
        }
        let half = match section {
            Section::Bump { length } => 0.5 * length,
            Section::Step => f64::INFINITY,
        };
        let edge = match self.edge {
            EdgeKind::Sharp => {
                forbid("edge_radius_m", self.edge_radius_m, "edge = \"sharp\"")?;
                forbid("ramp_length_m", self.ramp_length_m, "edge = \"sharp\"")?;
                Edge::Sharp
            }
            EdgeKind::Rounded => {
                forbid("ramp_length_m", self.ramp_length_m, "edge = \"rounded\"")?;
                let r = positive(
                    "edge_radius_m",
                    require("edge_radius_m", self.edge_radius_m)?,
                )?;
                if r > height.abs() || r > half {
                    return Err(RoadError::invalid(
                        "edge_radius_m",
                        format!(
                            "must be ≤ the height ({}) and ≤ half the length",
                            height.abs()
                        ),
                    ));
                }
                Edge::Rounded { radius: r }
            }
            EdgeKind::Ramped => {
                forbid("edge_radius_m", self.edge_radius_m, "edge = \"ramped\"")?;
                let a = positive(
                    "ramp_length_m",
                    require("ramp_length_m", self.ramp_length_m)?,
                )?;
                if a > half {
                    return Err(RoadError::invalid(
                        "ramp_length_m",
                        "must be ≤ half the length",
                    ));
                }
                Edge::Ramped { length: a }
            }
        };
        let angle_deg = finite("angle_deg", self.angle_deg)?;
        if angle_deg.abs() >= 89.0 {
            return Err(RoadError::invalid("angle_deg", "must be within ±89°"));
        }
        let lateral = self.lateral()?;
        Ok(Obstacle::new(
            section,
            height,
            edge,
            finite("x_m", self.x_m)?,
            finite("y_m", self.y_m)?,
            angle_deg.to_radians(),
            lateral,
        ))
    }

    fn lateral(&self) -> Result<Lateral, RoadError> {
        let width = positive(
            "track_width_m",
            self.track_width_m.unwrap_or(DEFAULT_TRACK_WIDTH_M),
        )?;
        let band = positive(
            "track_band_m",
            self.track_band_m.unwrap_or(DEFAULT_TRACK_BAND_M),
        )?;
        if self.track == Track::All && (self.track_width_m.is_some() || self.track_band_m.is_some())
        {
            return Err(RoadError::invalid(
                "track",
                "track_width_m/track_band_m need track = \"left\", \"right\" or \"both\"",
            ));
        }
        if band >= width && self.track == Track::Both {
            return Err(RoadError::invalid(
                "track_band_m",
                "must be smaller than track_width_m",
            ));
        }
        let left = (0.5 * width - 0.5 * band, 0.5 * width + 0.5 * band);
        let right = (-left.1, -left.0);
        Ok(match self.track {
            Track::All => Lateral::All,
            Track::Left => Lateral::Band(left.0, left.1),
            Track::Right => Lateral::Band(right.0, right.1),
            Track::Both => Lateral::Bands([right, left]),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Road;

    fn build(text: &str) -> Result<AnyRoad, RoadError> {
        RoadConfig::from_toml_str(text, Path::new("test.toml"))?.build(Path::new("."))
    }

    #[test]
    fn oblique_cleat_on_flat() {
        let r = build(
            "kind = \"layers\"\n[[layers]]\nkind = \"flat\"\nheight_m = 0.1\n\
             [[layers]]\nkind = \"cleat\"\nheight_m = 0.01\nlength_m = 0.02\nx_m = 2.0\nangle_deg = 43.5\n",
        )
        .unwrap();
        assert_eq!(r.height(0.0, 0.0), 0.1);
        assert!((r.height(2.01, 0.0) - 0.11).abs() < 1e-15);
    }

    #[test]
    fn unknown_key_is_named() {
        let e =
            build("kind = \"cleat\"\nheight_m = 0.01\nlength_m = 0.02\nhieght = 3\n").unwrap_err();
        assert!(e.to_string().contains("hieght"), "{e}");
        let e = build("kind = \"flat\"\nfriction = 1\nslope = 3\n").unwrap_err();
        assert!(
            e.to_string().contains("slope") && e.to_string().contains("line 3"),
            "{e}"
        );
    }

    #[test]
    fn bad_values_name_their_key() {
        let e = build("kind = \"pothole\"\ndepth_m = -0.05\nlength_m = 0.5\n").unwrap_err();
        assert!(e.to_string().contains("depth_m"), "{e}");
        let e = build("kind = \"cleat\"\nheight_m = 0.01\n").unwrap_err();
        assert!(e.to_string().contains("length_m"), "{e}");
        let e = build(
            "kind = \"layers\"\n[[layers]]\nkind = \"flat\"\n[[layers]]\nkind = \"step\"\nheight_m = 0.01\nedge = \"rounded\"\nedge_radius_m = 0.02\n",
        )
        .unwrap_err();
        assert!(e.to_string().contains("layers[1].edge_radius_m"), "{e}");
    }

    #[test]
    fn iso8608_keys() {
        let r = build("kind = \"iso8608\"\npreset = \"bad_asphalt\"\nlength_m = 100\nseed = 3\n")
            .unwrap();
        assert!(r.height(10.0, 0.3).abs() < 0.2);
        let e = build("kind = \"iso8608\"\nclass = \"C\"\ngd_n0_m3 = 1e-4\n").unwrap_err();
        assert!(e.to_string().contains("exactly one"), "{e}");
        let e = build("kind = \"iso8608\"\nclass = \"Q\"\n").unwrap_err();
        assert!(e.to_string().contains("class"), "{e}");
        let e = build("kind = \"iso8608\"\nclass = \"A\"\ndx_m = 0.1\n").unwrap_err();
        assert!(e.to_string().contains("n_max_cycles_per_m"), "{e}");
        let e = build("kind = \"iso8608\"\nclass = \"A\"\nlr_coherence = 0.5\n").unwrap_err();
        assert!(e.to_string().contains("lr_model"), "{e}");
    }

    #[test]
    fn tracks_select_bands() {
        let r = build(
            "kind = \"step\"\nheight_m = 0.02\ntrack = \"right\"\ntrack_width_m = 1.6\ntrack_band_m = 0.4\n",
        )
        .unwrap();
        assert_eq!(r.height(1.0, -0.8), 0.02);
        assert_eq!(r.height(1.0, -0.59), 0.0);
        assert_eq!(r.height(1.0, 0.8), 0.0);
        let both = build("kind = \"step\"\nheight_m = 0.02\ntrack = \"both\"\n").unwrap();
        assert_eq!(both.height(1.0, 0.75), 0.02);
        assert_eq!(both.height(1.0, -0.75), 0.02);
        assert_eq!(both.height(1.0, 0.0), 0.0);
    }
}
