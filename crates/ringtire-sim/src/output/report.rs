//! `report.html`: one self-contained page (no scripts, no external files) with the run's
//! facts, warnings, metrics, spectral peaks and every plot inline, each with a legend.

use std::fmt::Write as _;
use std::path::Path;

use crate::analysis::Spectrum;
use crate::error::SimError;
use crate::output::atomic::write_file;
use crate::output::summary::Summary;
use crate::plots::Plot;

/// Page style: readable on screen and in print.
pub(crate) const STYLE: &str = "body{font-family:system-ui,sans-serif;max-width:1000px;margin:2em auto;padding:0 1em;color:#222}\
h1{font-size:1.6em}h2{font-size:1.25em;margin-top:2em;border-bottom:1px solid #ccc}\
table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ccc;padding:.25em .6em;text-align:left}\
th{background:#f3f3f3}td.num{text-align:right;font-variant-numeric:tabular-nums}\
.legend{color:#444;font-size:.95em;max-width:60em}.warn{color:#a33}figure{margin:1em 0}svg{max-width:100%;height:auto}";

/// Escape `s` for HTML text and attributes.
pub(crate) fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Write the report for `summary` into `dir/report.html`, inlining `dir/plots/<plot>`.
pub fn write_report(
    dir: &Path,
    summary: &Summary,
    description: &str,
    spectra: &[Spectrum],
    plots: &[Plot],
    mat_written: bool,
) -> Result<(), SimError> {
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{0} — ringtire</title>\
         <style>{STYLE}</style></head><body>\n<h1>{0}</h1>\n",
        esc(&summary.scenario)
    );
    if !description.is_empty() {
        let _ = writeln!(h, "<p>{}</p>", esc(description));
    }
    facts(&mut h, summary);
    warnings(&mut h, &summary.warnings);
    metrics(&mut h, summary);
    peaks(&mut h, spectra);
    h.push_str("<h2>Plots</h2>\n");
    for plot in plots {
        let path = dir.join("plots").join(&plot.file);
        let svg = std::fs::read_to_string(&path).map_err(|e| SimError::io(&path, e))?;
        let svg = svg.trim_start();
        let svg = match svg.strip_prefix("<?xml") {
            Some(rest) => rest.split_once("?>").map_or(rest, |(_, r)| r),
            None => svg,
        };
        let _ = writeln!(
            h,
            "<figure><h3>{}</h3>{svg}<figcaption class=\"legend\">{} (file: plots/{})</figcaption></figure>",
            esc(&plot.title),
            esc(&plot.legend),
            esc(&plot.file)
        );
    }
    files(&mut h, mat_written);
    h.push_str("</body></html>\n");
    write_file(&dir.join("report.html"), h.as_bytes())
}

/// The run facts table.
fn facts(h: &mut String, s: &Summary) {
    h.push_str("<h2>Run</h2>\n<table>\n");
    let rows = [
        ("kind", s.kind.clone()),
        ("simulated time", format!("{} s", s.simulated_s)),
        (
            "integrator step",
            format!("{} s ({} steps)", s.step_s, s.steps),
        ),
        ("recording rate", format!("{} Hz", s.output_rate_hz)),
        ("wall-clock time", format!("{:.3} s", s.wall_s)),
        (
            "real-time factor",
            format!("{:.1} × faster than real time", s.real_time_factor),
        ),
    ];
    for (k, v) in rows {
        let _ = writeln!(h, "<tr><th>{k}</th><td>{}</td></tr>", esc(&v));
    }
    h.push_str("</table>\n");
}

/// The warnings list (or a line saying there are none).
fn warnings(h: &mut String, list: &[String]) {
    h.push_str("<h2>Warnings</h2>\n");
    if list.is_empty() {
        h.push_str("<p>None.</p>\n");
    } else {
        h.push_str("<ul>\n");
        for w in list {
            let _ = writeln!(h, "<li class=\"warn\">{}</li>", esc(w));
        }
        h.push_str("</ul>\n");
    }
}

/// Scalar metrics in one table; per-channel metrics in one table each.
fn metrics(h: &mut String, s: &Summary) {
    h.push_str(
        "<h2>Metrics</h2>\n<p class=\"legend\">Key names carry their unit \
                (<code>_m</code> metres, <code>_mps2</code> m/s², <code>_deg</code> degrees, \
                <code>_hz</code> hertz). The same values are in summary.json.</p>\n<table>\n",
    );
    for (k, v) in &s.metrics {
        if let Some(x) = v.as_f64() {
            let _ = writeln!(
                h,
                "<tr><th>{}</th><td class=\"num\">{}</td></tr>",
                esc(k),
                fmt_num(x)
            );
        }
    }
    h.push_str("</table>\n");
    for (k, v) in &s.metrics {
        if k == "psd_peaks_hz" {
            continue;
        }
        if let Some(map) = v.as_object() {
            let _ = writeln!(h, "<h3>{}</h3>\n<table>", esc(k));
            for (name, x) in map {
                let text = x.as_f64().map_or_else(|| esc(&x.to_string()), fmt_num);
                let _ = writeln!(
                    h,
                    "<tr><th>{}</th><td class=\"num\">{text}</td></tr>",
                    esc(name)
                );
            }
            h.push_str("</table>\n");
        }
    }
}

/// The spectral peaks of every analysed channel.
fn peaks(h: &mut String, spectra: &[Spectrum]) {
    if spectra.is_empty() {
        return;
    }
    h.push_str("<h2>Spectral peaks</h2>\n<p class=\"legend\">Local maxima of each channel's \
                Welch PSD inside the analysis band whose prominence (height above the higher \
                of the two neighbouring valleys, in dB) passes the threshold; frequencies are \
                interpolated between bins. See docs/outputs.md for the rule.</p>\n\
                <table><tr><th>channel</th><th>peaks [Hz] (prominence dB)</th><th>resolution</th></tr>\n");
    for s in spectra {
        let list: Vec<String> = s
            .peaks
            .iter()
            .map(|p| format!("{:.1} ({:.1})", p.freq_hz, p.prominence_db))
            .collect();
        let _ = writeln!(
            h,
            "<tr><th>{}</th><td>{}</td><td class=\"num\">{:.2} Hz, {} segments</td></tr>",
            esc(&s.channel),
            if list.is_empty() {
                "none".to_string()
            } else {
                list.join(", ")
            },
            s.psd.resolution_hz(),
            s.psd.segments
        );
    }
    h.push_str("</table>\n");
}

/// What each file in the folder is.
fn files(h: &mut String, mat_written: bool) {
    h.push_str("<h2>Files in this folder</h2>\n<table>\n");
    let mut rows = vec![
        ("summary.json", "the facts and metrics above, for scripts"),
        (
            "timeseries.csv",
            "every recorded channel at the recording rate; header name[unit], SI units, first column time[s]",
        ),
    ];
    if mat_written {
        rows.push(("timeseries.mat", "the same time series for MATLAB/Octave/scipy: time, one column per channel, names and units"));
    }
    rows.push(("plots/*.svg", "the plots above, as separate vector files"));
    for (f, what) in rows {
        let _ = writeln!(h, "<tr><th>{f}</th><td>{}</td></tr>", esc(what));
    }
    h.push_str("</table>\n");
}

/// A number for a table cell: 4 significant digits, exponent form when very small or large.
fn fmt_num(x: f64) -> String {
    let a = x.abs();
    if a != 0.0 && !(1e-3..1e6).contains(&a) {
        format!("{x:.3e}")
    } else {
        format!("{}", (x * 1e4).round() / 1e4)
    }
}
