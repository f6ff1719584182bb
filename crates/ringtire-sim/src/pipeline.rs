//! From a loaded scenario to a results folder: build the experiment, run it (and its
//! baseline), analyse, and write every output into a staging folder that is renamed into
//! place only when all of it succeeded.

use std::path::Path;

use serde_json::{Value, json};

use ringtire_core::Channel;

use crate::analysis::{self, Spectrum, metrics};
use crate::error::SimError;
use crate::experiment::Experiment;
use crate::output::atomic::Staging;
use crate::output::csv::write_csv;
use crate::output::mat::write_mat;
use crate::output::report::write_report;
use crate::output::summary::{Metrics, Summary};
use crate::plots;
use crate::recording::Recording;
use crate::runner;
use crate::scenario::{Baseline, Scenario};

/// Which road a built experiment drives on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RoadChoice {
    /// The scenario's `[road]`.
    AsWritten,
    /// A flat, level road (for `[analysis] baseline = "smooth"`).
    Smooth,
}

/// Metrics of one kind of experiment, computed from its recording from the given sample on.
pub type KindMetrics = Box<dyn Fn(&Recording, usize) -> Metrics>;

/// A built experiment and how to present it.
pub struct Setup {
    /// The experiment to step.
    pub experiment: Box<dyn Experiment>,
    /// Channels drawn as time histories when `[output] time_channels` is absent.
    pub time_channels: Vec<String>,
    /// Loops drawn when `[output] loops` is absent.
    pub loops: Vec<[String; 2]>,
    /// The kind's own metrics.
    pub metrics: KindMetrics,
}

/// A recording and the run facts, with the model's warnings.
struct Ran {
    output: runner::RunOutput,
    /// Default plot channels of the experiment kind.
    setup_time_channels: Vec<String>,
    /// Default loops of the experiment kind.
    setup_loops: Vec<[String; 2]>,
    metrics: KindMetrics,
}

fn run_one(
    scenario: &Scenario,
    build: &mut dyn FnMut(RoadChoice) -> Result<Setup, SimError>,
    road: RoadChoice,
) -> Result<Ran, SimError> {
    let (steps, decimation) = scenario
        .grid()
        .counts()
        .map_err(|e| scenario.invalid(&format!("scenario.{}", e.key), e.message))?;
    let mut setup = build(road)?;
    check_channel_names(scenario, &setup.experiment.channels())?;
    let output = runner::run(
        setup.experiment.as_mut(),
        steps,
        decimation,
        scenario.scenario.step_s,
    )?;
    Ok(Ran {
        output,
        setup_time_channels: setup.time_channels,
        setup_loops: setup.loops,
        metrics: setup.metrics,
    })
}

/// Every channel the scenario names (`[analysis] psd_channels` and `delta_channels`,
/// `[output] time_channels` and `loops`) is one the run will record, checked before it runs:
/// a recorded channel, or `delta.<name>` of a delta channel when the smooth baseline is on.
fn check_channel_names(scenario: &Scenario, channels: &[Channel]) -> Result<(), SimError> {
    let recorded = |n: &str| channels.iter().any(|c| c.name == n);
    let listing = || {
        let names: Vec<&str> = channels.iter().map(|c| c.name.as_str()).collect();
        names.join(", ")
    };
    let (analysis, output) = (&scenario.analysis, &scenario.output);
    let baseline = analysis.baseline == Some(Baseline::Smooth);
    let deltas = analysis.delta_channels.as_deref();
    let known = |n: &str| {
        recorded(n)
            || n.strip_prefix("delta.").is_some_and(|base| {
                baseline && recorded(base) && deltas.is_none_or(|d| d.iter().any(|x| x == base))
            })
    };
    let unknown = |key: &str, n: &str| {
        let hint = if n.starts_with("delta.") && !baseline {
            " (a `delta.` channel needs [analysis] baseline = \"smooth\")"
        } else {
            ""
        };
        scenario.invalid(
            key,
            format!(
                "`{n}` is not a recorded channel{hint} (recorded: {})",
                listing()
            ),
        )
    };
    for n in deltas.unwrap_or_default() {
        if !recorded(n) {
            return Err(unknown("analysis.delta_channels", n));
        }
    }
    let psd = analysis
        .psd_channels
        .iter()
        .map(|n| ("analysis.psd_channels", n));
    let time = output.time_channels.iter().flatten();
    let time = time.map(|n| ("output.time_channels", n));
    let loops = output.loops.iter().flatten().flatten();
    let loops = loops.map(|n| ("output.loops", n));
    if let Some((key, n)) = psd.chain(time).chain(loops).find(|(_, n)| !known(n)) {
        return Err(unknown(key, n));
    }
    Ok(())
}

/// Run `scenario` with experiments from `build` and write its results to `out`.
///
/// Nothing is written to `out` unless every step succeeds; a previous result in `out` is
/// replaced only then.
pub fn execute(
    scenario: &Scenario,
    build: &mut dyn FnMut(RoadChoice) -> Result<Setup, SimError>,
    out: &Path,
) -> Result<Summary, SimError> {
    let analysis_cfg = &scenario.analysis;
    let main = run_one(scenario, build, RoadChoice::AsWritten)?;
    let mut recording = main.output.recording;
    let mut warnings = main.output.warnings;
    let first = analysis::start_index(&recording, analysis_cfg.start_s);

    // Baseline run on a smooth road, deltas of channels and of metrics.
    let baseline = if analysis_cfg.baseline == Some(Baseline::Smooth) {
        let base = run_one(scenario, build, RoadChoice::Smooth)?;
        let names = analysis_cfg
            .delta_channels
            .clone()
            .unwrap_or_else(|| recording.channels.iter().map(|c| c.name.clone()).collect());
        recording
            .add_deltas(&base.output.recording, &names)
            .map_err(|m| scenario.invalid("analysis.delta_channels", m))?;
        Some(base)
    } else {
        None
    };
    let mut metrics_map = (main.metrics)(&recording, first);
    if let Some(base) = baseline {
        let base_metrics = (base.metrics)(&base.output.recording, first);
        for (k, v) in &base_metrics {
            if let (Some(a), Some(b)) = (metrics_map.get(k).and_then(Value::as_f64), v.as_f64()) {
                metrics_map.insert(format!("delta_{k}"), json!(a - b));
            }
        }
        metrics_map.insert("baseline".to_string(), Value::Object(base_metrics));
        warnings.extend(
            base.output
                .warnings
                .into_iter()
                .map(|w| format!("baseline: {w}")),
        );
    }

    // Spectra and channel statistics.
    let spectra = analysis::spectra(&recording, analysis_cfg, &mut warnings)?;
    add_spectral_metrics(&mut metrics_map, &recording, &spectra, first);

    let simulated_s = main.output.simulated_s;
    let summary = Summary {
        scenario: scenario.scenario.name.clone(),
        kind: scenario.scenario.kind.as_str().to_string(),
        simulated_s,
        wall_s: main.output.wall_s,
        real_time_factor: Summary::real_time_factor(simulated_s, main.output.wall_s),
        steps: main.output.steps,
        step_s: scenario.scenario.step_s,
        output_rate_hz: scenario.scenario.output_rate_hz,
        warnings,
        metrics: metrics_map,
    };

    // Write everything into the staging folder, then move it into place.
    let staging = Staging::new(out)?;
    let dir = staging.path();
    write_csv(&recording, &dir.join("timeseries.csv"))?;
    if scenario.output.mat {
        write_mat(&recording, &dir.join("timeseries.mat"))?;
    }
    summary.write(&dir.join("summary.json"))?;
    if scenario.output.plots {
        let plot_dir = dir.join("plots");
        std::fs::create_dir(&plot_dir).map_err(|e| SimError::io(&plot_dir, e))?;
        let time_channels = scenario
            .output
            .time_channels
            .clone()
            .unwrap_or_else(|| recorded(&recording, &main.setup_time_channels));
        let loops = scenario.output.loops.clone().unwrap_or_else(|| {
            main.setup_loops
                .into_iter()
                .filter(|pair| pair.iter().all(|n| recording.index(n).is_some()))
                .collect()
        });
        let mut all = plots::time_histories(&recording, &time_channels, &plot_dir)?;
        all.extend(plots::spectra(&spectra, &plot_dir)?);
        all.extend(plots::loops(&recording, &loops, &plot_dir)?);
        write_report(
            dir,
            &summary,
            &scenario.scenario.description,
            &spectra,
            &all,
            scenario.output.mat,
        )?;
    }
    staging.commit()?;
    Ok(summary)
}

/// The default plot channels that exist: `delta.<name>` falls back to `<name>` when
/// `<name>` got no delta; names not recorded are dropped.
fn recorded(rec: &Recording, names: &[String]) -> Vec<String> {
    names
        .iter()
        .filter_map(|n| {
            let plain = n.strip_prefix("delta.").unwrap_or(n);
            [n.as_str(), plain]
                .into_iter()
                .find(|c| rec.index(c).is_some())
                .map(str::to_string)
        })
        .collect()
}

/// `psd_peaks_hz`, `psd_peaks` (with prominence), and `rms` / `peak_to_peak` of every
/// analysed channel (from sample `first` on).
fn add_spectral_metrics(m: &mut Metrics, rec: &Recording, spectra: &[Spectrum], first: usize) {
    if spectra.is_empty() {
        return;
    }
    let mut peaks_hz = Metrics::new();
    let mut details = Metrics::new();
    let mut rms = Metrics::new();
    let mut p2p = Metrics::new();
    for s in spectra {
        let round = |f: f64| (f * 100.0).round() / 100.0;
        peaks_hz.insert(
            s.channel.clone(),
            json!(s.peaks.iter().map(|p| round(p.freq_hz)).collect::<Vec<_>>()),
        );
        details.insert(
            s.channel.clone(),
            json!(
                s.peaks
                    .iter()
                    .map(|p| json!({
                        "freq_hz": round(p.freq_hz),
                        "prominence_db": (p.prominence_db * 10.0).round() / 10.0,
                        "density": p.density,
                    }))
                    .collect::<Vec<_>>()
            ),
        );
        if let Some((x, _)) = rec.get(&s.channel) {
            rms.insert(s.channel.clone(), json!(metrics::rms(&x[first..])));
            p2p.insert(s.channel.clone(), json!(metrics::peak_to_peak(&x[first..])));
        }
    }
    m.insert("psd_peaks_hz".to_string(), Value::Object(peaks_hz));
    m.insert("psd_peaks".to_string(), Value::Object(details));
    m.insert("rms".to_string(), Value::Object(rms));
    m.insert("peak_to_peak".to_string(), Value::Object(p2p));
}
