//! The scenario file (TOML): what to simulate, for how long, and what to analyse and write.
//! The schema is documented for users in `docs/scenarios.md`.
//!
//! This module owns `[scenario]`, `[tire]`, `[analysis]` and `[output]`. The model tables
//! (`[road]`, `[rig]`, `[vehicle]`, `[maneuver]`) belong to the model crates and are parsed
//! with their types by [`Scenario::table`], from the same text so that errors still point at
//! the line and key. Every table refuses unknown keys. Paths are relative to the scenario file.

use std::marker::PhantomData;
use std::path::{Path, PathBuf};

use serde::de::{DeserializeOwned, DeserializeSeed, IgnoredAny, MapAccess, Visitor};
use serde::{Deserialize, Deserializer};

use crate::analysis::psd::{Detrend, Window};
use crate::error::SimError;
use crate::runner::TimeGrid;

/// The kind of experiment a scenario describes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    /// The fixed-axle tire test rig (`[rig]`).
    Rig,
    /// The full vehicle (`[vehicle]`, `[maneuver]`).
    Vehicle,
}

impl Kind {
    /// The name used in the file.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Rig => "rig",
            Self::Vehicle => "vehicle",
        }
    }
}

/// `[scenario]`: identity and time grid.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioSection {
    /// Name reported in `summary.json`.
    pub name: String,
    /// Experiment kind.
    pub kind: Kind,
    /// One line saying what the scenario shows (shown in the report).
    #[serde(default)]
    pub description: String,
    /// Simulated duration [s].
    pub duration_s: f64,
    /// Fixed integrator step [s].
    pub step_s: f64,
    /// Recording rate [Hz]; the step rate must be a whole multiple of it.
    pub output_rate_hz: f64,
}

/// Tire model selection.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TireModel {
    /// Steady-state Magic Formula.
    MfSteady,
    /// Magic Formula with first-order slip relaxation.
    MfRelaxed,
    /// Rigid ring with contact mass and transient slip (seed paper).
    RigidRing,
}

/// `[tire]`: the tire on the rig, or on every wheel of the vehicle.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TireSection {
    /// Tire property file (.tir), relative to the scenario file.
    pub tir: PathBuf,
    /// Tire model.
    pub model: TireModel,
    /// 3D tandem elliptical cam enveloping (true) or a single contact point (false).
    #[serde(default = "yes")]
    pub enveloping: bool,
    /// Optional rigid-ring parameter overrides (TOML), relative to the scenario file.
    pub ring: Option<PathBuf>,
    /// Record the rolling tire's modal coordinates as `mode.<name>` channels
    /// (`ringtire_tire::modes::ModalFilter`; rigid ring on the rig only).
    #[serde(default)]
    pub modal_coordinates: bool,
}

fn yes() -> bool {
    true
}

/// What the baseline run differs in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Baseline {
    /// The same run on a flat, level road (z = 0, same friction scale 1).
    Smooth,
}

/// `[analysis]`: spectra, peaks, baseline deltas.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AnalysisSection {
    /// Channels whose Welch PSD is computed and searched for peaks.
    #[serde(default)]
    pub psd_channels: Vec<String>,
    /// Welch segment length [s] (shortened to the record, with a warning, if longer).
    #[serde(default = "default_segment_s")]
    pub psd_segment_s: f64,
    /// Segment taper.
    #[serde(default)]
    pub psd_window: Window,
    /// Overlap of consecutive segments, as a fraction of the segment [-], in [0, 1).
    #[serde(default = "default_overlap")]
    pub psd_overlap: f64,
    /// Trend removed from each segment.
    #[serde(default)]
    pub psd_detrend: Detrend,
    /// Band searched for peaks [Hz] (default: 0 to Nyquist).
    pub psd_band_hz: Option<[f64; 2]>,
    /// Minimum peak prominence [dB].
    #[serde(default = "default_prominence_db")]
    pub psd_prominence_db: f64,
    /// Most peaks reported per channel.
    #[serde(default = "default_max_peaks")]
    pub psd_max_peaks: usize,
    /// Start of the analysed part of the record [s] (skips a settling transient).
    #[serde(default)]
    pub start_s: f64,
    /// Run a baseline and record `delta.<channel>` = run − baseline.
    pub baseline: Option<Baseline>,
    /// Channels that get a delta (default: every channel).
    pub delta_channels: Option<Vec<String>>,
}

fn default_segment_s() -> f64 {
    0.5
}
fn default_overlap() -> f64 {
    0.5
}
fn default_prominence_db() -> f64 {
    3.0
}
fn default_max_peaks() -> usize {
    10
}

impl Default for AnalysisSection {
    fn default() -> Self {
        Self {
            psd_channels: Vec::new(),
            psd_segment_s: default_segment_s(),
            psd_window: Window::default(),
            psd_overlap: default_overlap(),
            psd_detrend: Detrend::default(),
            psd_band_hz: None,
            psd_prominence_db: default_prominence_db(),
            psd_max_peaks: default_max_peaks(),
            start_s: 0.0,
            baseline: None,
            delta_channels: None,
        }
    }
}

/// `[output]`: which files to write besides `summary.json` and `timeseries.csv`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputSection {
    /// Also write `timeseries.mat` (MATLAB level 5 / v7).
    #[serde(default)]
    pub mat: bool,
    /// Write `plots/*.svg` and `report.html`.
    #[serde(default = "yes")]
    pub plots: bool,
    /// Channels drawn as time histories (default: chosen by the experiment kind).
    pub time_channels: Option<Vec<String>>,
    /// Pairs `[x, y]` drawn as loops, e.g. `["kappa", "fx"]` (default: by experiment kind).
    pub loops: Option<Vec<[String; 2]>>,
}

impl Default for OutputSection {
    fn default() -> Self {
        Self {
            mat: false,
            plots: true,
            time_channels: None,
            loops: None,
        }
    }
}

/// The tables this crate parses; the model tables are checked for presence only here.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Document {
    scenario: ScenarioSection,
    tire: Option<TireSection>,
    #[serde(default)]
    analysis: AnalysisSection,
    #[serde(default)]
    output: OutputSection,
    // The model tables: accepted here, parsed by `Scenario::table`.
    #[serde(rename = "road")]
    _road: Option<IgnoredAny>,
    #[serde(rename = "rig")]
    _rig: Option<IgnoredAny>,
    #[serde(rename = "vehicle")]
    _vehicle: Option<IgnoredAny>,
    #[serde(rename = "maneuver")]
    _maneuver: Option<IgnoredAny>,
}

/// A loaded scenario file.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// The file it came from.
    pub file: PathBuf,
    /// Its text (model tables are parsed from it on demand).
    text: String,
    /// `[scenario]`.
    pub scenario: ScenarioSection,
    /// `[tire]`, if present.
    pub tire: Option<TireSection>,
    /// `[analysis]`.
    pub analysis: AnalysisSection,
    /// `[output]`.
    pub output: OutputSection,
}

impl Scenario {
    /// Read and check the scenario file at `file`.
    pub fn load(file: &Path) -> Result<Self, SimError> {
        let text = std::fs::read_to_string(file).map_err(|e| SimError::io(file, e))?;
        Self::parse(&text, file)
    }

    /// Parse and check scenario `text` that came from `file` (for paths and messages).
    pub fn parse(text: &str, file: &Path) -> Result<Self, SimError> {
        let doc: Document = toml::from_str(text).map_err(|e| parse_error(file, text, &e))?;
        let scenario = Self {
            file: file.to_path_buf(),
            text: text.to_string(),
            scenario: doc.scenario,
            tire: doc.tire,
            analysis: doc.analysis,
            output: doc.output,
        };
        scenario.check()?;
        Ok(scenario)
    }

    /// The folder that relative paths in the file start from.
    pub fn dir(&self) -> &Path {
        self.file.parent().unwrap_or(Path::new("."))
    }

    /// `path` as written in the file, resolved against the file's folder.
    pub fn resolve(&self, path: &Path) -> PathBuf {
        if path.is_absolute() {
            path.to_path_buf()
        } else {
            self.dir().join(path)
        }
    }

    /// The time grid of `[scenario]`.
    pub fn grid(&self) -> TimeGrid {
        TimeGrid {
            duration_s: self.scenario.duration_s,
            step_s: self.scenario.step_s,
            output_rate_hz: self.scenario.output_rate_hz,
        }
    }

    /// Parse the top-level table `name` (e.g. `"rig"`) as `T`; `None` if the file has none.
    /// Errors point at the line and key in the scenario file.
    pub fn table<T: DeserializeOwned>(&self, name: &'static str) -> Result<Option<T>, SimError> {
        let de = toml::Deserializer::parse(&self.text)
            .map_err(|e| parse_error(&self.file, &self.text, &e))?;
        TableSeed::<T>(name, PhantomData)
            .deserialize(de)
            .map_err(|e| parse_error(&self.file, &self.text, &e))
    }

    /// The table `name`, required for this scenario's kind.
    pub fn required_table<T: DeserializeOwned>(&self, name: &'static str) -> Result<T, SimError> {
        self.table(name)?.ok_or_else(|| {
            self.invalid(
                name,
                format!(
                    "a `{}` scenario needs a [{name}] table",
                    self.scenario.kind.as_str()
                ),
            )
        })
    }

    /// An [`SimError::Invalid`] for `key` in this file.
    pub fn invalid(&self, key: &str, message: impl Into<String>) -> SimError {
        SimError::Invalid {
            file: self.file.clone(),
            key: key.to_string(),
            message: message.into(),
        }
    }

    /// Range checks that serde cannot express.
    fn check(&self) -> Result<(), SimError> {
        self.grid()
            .counts()
            .map_err(|e| self.invalid(&format!("scenario.{}", e.key), e.message))?;
        let a = &self.analysis;
        if !(a.psd_segment_s.is_finite() && a.psd_segment_s > 0.0) {
            return Err(self.invalid("analysis.psd_segment_s", "must be a positive number"));
        }
        if !(0.0..1.0).contains(&a.psd_overlap) {
            return Err(self.invalid("analysis.psd_overlap", "must be in [0, 1)"));
        }
        if let Some([lo, hi]) = a.psd_band_hz
            && !(lo.is_finite() && hi.is_finite() && 0.0 <= lo && lo < hi)
        {
            return Err(self.invalid(
                "analysis.psd_band_hz",
                "must be [low, high] with 0 ≤ low < high",
            ));
        }
        if !(a.psd_prominence_db.is_finite() && a.psd_prominence_db >= 0.0) {
            return Err(self.invalid("analysis.psd_prominence_db", "must be ≥ 0"));
        }
        if !(a.start_s.is_finite() && a.start_s >= 0.0 && a.start_s < self.scenario.duration_s) {
            return Err(self.invalid("analysis.start_s", "must be in [0, duration_s)"));
        }
        Ok(())
    }
}

/// A one-line parse error: file, line, column, the table, and toml's message.
fn parse_error(file: &Path, text: &str, e: &toml::de::Error) -> SimError {
    let (line, column, table) = match e.span() {
        Some(span) => {
            let start = span.start.min(text.len());
            let before = &text[..start];
            let line = before.matches('\n').count() + 1;
            let column = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
            // a span may start at a table's own header (a field unknown to a `kind`)
            let line_end = text[start..].find('\n').map_or(text.len(), |i| start + i);
            (line, column, enclosing_table(&text[..line_end]))
        }
        None => (0, 0, None),
    };
    let message = e.message().trim().replace('\n', " ");
    let message = match table {
        Some(t) => format!("in [{t}]: {message}"),
        None => message,
    };
    SimError::Parse {
        file: file.to_path_buf(),
        line,
        column,
        message,
    }
}

/// The last `[table]` header in `before` (the table of a position on its last line).
fn enclosing_table(before: &str) -> Option<String> {
    before.lines().rev().find_map(|l| {
        let l = l.trim();
        (l.starts_with('[') && !l.starts_with("[[") && l.contains(']'))
            .then(|| l[1..l.find(']').unwrap_or(l.len())].trim().to_string())
    })
}

/// Deserializes one top-level table of a document, skipping the others.
struct TableSeed<T>(&'static str, PhantomData<T>);

impl<'de, T: DeserializeOwned> DeserializeSeed<'de> for TableSeed<T> {
    type Value = Option<T>;
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Option<T>, D::Error> {
        d.deserialize_map(self)
    }
}

impl<'de, T: DeserializeOwned> Visitor<'de> for TableSeed<T> {
    type Value = Option<T>;
    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "a document with a [{}] table", self.0)
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Option<T>, A::Error> {
        let mut found = None;
        while let Some(key) = map.next_key::<String>()? {
            if key == self.0 {
                found = Some(map.next_value::<T>()?);
            } else {
                map.next_value::<IgnoredAny>()?;
            }
        }
        Ok(found)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MINIMAL: &str = r#"
[scenario]
name = "t"
kind = "rig"
duration_s = 1.0
step_s = 0.001
output_rate_hz = 500.0
"#;

    fn load(text: &str) -> Result<Scenario, SimError> {
        Scenario::parse(text, Path::new("dir/s.toml"))
    }

    #[test]
    fn a_minimal_scenario_loads_with_defaults() {
        let s = load(MINIMAL).unwrap();
        assert_eq!(s.scenario.kind, Kind::Rig);
        assert_eq!(s.analysis.psd_segment_s, 0.5);
        assert!(s.output.plots && !s.output.mat);
        assert_eq!(s.resolve(Path::new("../x.tir")), Path::new("dir/../x.tir"));
    }

    #[test]
    fn an_unknown_key_names_file_line_table_and_key() {
        let text = format!("{MINIMAL}speed = 3\n");
        let msg = load(&text).unwrap_err().to_string();
        assert!(msg.starts_with("dir/s.toml:8:1: in [scenario]:"), "{msg}");
        assert!(msg.contains("unknown field `speed`"), "{msg}");
    }

    #[test]
    fn a_missing_key_is_named() {
        let text = MINIMAL.replace("duration_s = 1.0\n", "");
        let msg = load(&text).unwrap_err().to_string();
        assert!(msg.contains("missing field `duration_s`"), "{msg}");
    }

    #[test]
    fn an_inconsistent_grid_names_the_key() {
        let text = MINIMAL.replace("500.0", "300.0");
        let msg = load(&text).unwrap_err().to_string();
        assert!(
            msg.starts_with("dir/s.toml: key `scenario.output_rate_hz`"),
            "{msg}"
        );
    }

    #[test]
    fn model_tables_parse_on_demand_with_positions() {
        #[derive(Debug, Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Rig {
            speed_kmh: f64,
        }
        let text = format!("{MINIMAL}[rig]\nspeed_kmh = 39.0\n");
        let s = load(&text).unwrap();
        assert_eq!(s.table::<Rig>("rig").unwrap().unwrap().speed_kmh, 39.0);
        assert!(s.table::<Rig>("vehicle").unwrap().is_none());
        let bad = load(&format!("{MINIMAL}[rig]\nspeed_kph = 39.0\n")).unwrap();
        let msg = bad.table::<Rig>("rig").unwrap_err().to_string();
        assert!(
            msg.starts_with("dir/s.toml:9:1: in [rig]: unknown field `speed_kph`"),
            "{msg}"
        );
        let msg = bad
            .required_table::<Rig>("vehicle")
            .unwrap_err()
            .to_string();
        assert!(msg.contains("needs a [vehicle] table"), "{msg}");
    }
}
