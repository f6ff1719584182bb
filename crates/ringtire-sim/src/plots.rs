//! SVG plots of a run (plotters, SVG backend, no system fonts): stacked time histories,
//! PSDs on log–log axes with their peaks marked, and x–y loops such as force against slip.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::analysis::Spectrum;
use crate::error::SimError;
use crate::output::atomic::write_file;
use crate::recording::Recording;

/// Plot width [px].
const WIDTH: u32 = 960;
/// Height of one stacked panel [px].
const PANEL_HEIGHT: u32 = 210;
/// Height of a loop plot [px].
const LOOP_HEIGHT: u32 = 480;
/// Most panels in one file.
const MAX_PANELS: usize = 6;
/// The PSD axis spans at most this many decades below the largest density shown.
const PSD_DECADES: f64 = 8.0;
/// Line colour of the main trace.
const TRACE: RGBColor = RGBColor(31, 94, 168);
/// Colour of the peak markers.
const MARK: RGBColor = RGBColor(200, 60, 30);
/// Font of titles and labels.
const FONT: &str = "sans-serif";

/// One written plot, for the report.
#[derive(Debug, Clone, PartialEq)]
pub struct Plot {
    /// File name inside `plots/`.
    pub file: String,
    /// Title shown above it in the report.
    pub title: String,
    /// What it shows, for a new user.
    pub legend: String,
}

fn plot_error(path: &Path, e: impl std::fmt::Display) -> SimError {
    SimError::Output {
        path: path.to_path_buf(),
        message: format!("plot: {e}"),
    }
}

/// Draw `draw` into an SVG of `panels` stacked panels and write it to `path`.
fn svg_file<F>(path: &Path, panels: usize, panel_height: u32, draw: F) -> Result<(), SimError>
where
    F: FnOnce(&[DrawingArea<SVGBackend<'_>, Shift>]) -> Result<(), String>,
{
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, panel_height * panels as u32))
            .into_drawing_area();
        root.fill(&WHITE).map_err(|e| plot_error(path, e))?;
        let areas = root.split_evenly((panels, 1));
        draw(&areas).map_err(|e| plot_error(path, e))?;
        root.present().map_err(|e| plot_error(path, e))?;
    }
    write_file(path, svg.as_bytes())
}

/// A range that contains `values` with a small margin, never empty.
fn padded_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let span = hi - lo;
    let pad = if span > 0.0 {
        0.05 * span
    } else {
        0.1 * lo.abs().max(1e-9)
    };
    (lo - pad, hi + pad)
}

/// Time histories of `names`, up to [`MAX_PANELS`] stacked panels per file
/// (`time_1.svg`, `time_2.svg`, …).
pub fn time_histories(
    rec: &Recording,
    names: &[String],
    dir: &Path,
) -> Result<Vec<Plot>, SimError> {
    let mut plots = Vec::new();
    for (k, chunk) in names.chunks(MAX_PANELS).enumerate() {
        let file = format!("time_{}.svg", k + 1);
        svg_file(&dir.join(&file), chunk.len(), PANEL_HEIGHT, |areas| {
            for (area, name) in areas.iter().zip(chunk) {
                let (x, unit) = rec
                    .get(name)
                    .ok_or_else(|| format!("`{name}` is not a recorded channel"))?;
                line_panel(
                    area,
                    &rec.time,
                    x,
                    name,
                    "time [s]",
                    &format!("{name} [{unit}]"),
                )?;
            }
            Ok(())
        })?;
        plots.push(Plot {
            file,
            title: format!("Time histories: {}", chunk.join(", ")),
            legend: "Each panel is one recorded channel against simulated time, in SI units \
                     (the unit is in the axis label). Channels named delta.<name> are the run \
                     minus the same run on a smooth road: they show what the road input adds."
                .to_string(),
        });
    }
    Ok(plots)
}

/// One panel: `y` against `x`.
fn line_panel(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    x: &[f64],
    y: &[f64],
    caption: &str,
    x_desc: &str,
    y_desc: &str,
) -> Result<(), String> {
    let (x0, x1) = padded_range(x.iter().copied());
    let (y0, y1) = padded_range(y.iter().copied());
    let mut chart = ChartBuilder::on(area)
        .margin(8)
        .caption(caption, (FONT, 15))
        .x_label_area_size(32)
        .y_label_area_size(78)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(|e| e.to_string())?;
    chart
        .draw_series(LineSeries::new(
            x.iter().zip(y).map(|(a, b)| (*a, *b)),
            TRACE.stroke_width(1),
        ))
        .map_err(|e| e.to_string())?;
    Ok(())
}

/// PSDs on log–log axes with the reported peaks marked and labelled in Hz
/// (`psd_1.svg`, …).
pub fn spectra(spectra: &[Spectrum], dir: &Path) -> Result<Vec<Plot>, SimError> {
    let mut plots = Vec::new();
    for (k, chunk) in spectra.chunks(MAX_PANELS).enumerate() {
        let file = format!("psd_{}.svg", k + 1);
        svg_file(&dir.join(&file), chunk.len(), PANEL_HEIGHT, |areas| {
            areas
                .iter()
                .zip(chunk)
                .try_for_each(|(a, s)| psd_panel(a, s))
        })?;
        plots.push(Plot {
            file,
            title: format!(
                "Power spectral densities: {}",
                chunk
                    .iter()
                    .map(|s| s.channel.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            legend: "Welch power spectral density of each channel (unit² per Hz) against \
                     frequency, both axes logarithmic. A resonance of the tire or vehicle shows \
                     as a bump; the red dots are the peaks reported in summary.json \
                     (psd_peaks_hz), labelled with their frequency in Hz."
                .to_string(),
        });
    }
    Ok(plots)
}

/// One PSD panel.
fn psd_panel(area: &DrawingArea<SVGBackend<'_>, Shift>, s: &Spectrum) -> Result<(), String> {
    let points: Vec<(f64, f64)> = s
        .psd
        .freq_hz
        .iter()
        .zip(&s.psd.density)
        .skip(1)
        .map(|(f, d)| (*f, *d))
        .collect();
    let f0 = points.first().map_or(1.0, |p| p.0);
    let f1 = points.last().map_or(10.0, |p| p.0).max(f0 * 10.0);
    let d_max = points.iter().fold(0.0f64, |m, p| m.max(p.1));
    let d_max = if d_max > 0.0 { d_max } else { 1.0 };
    let d_floor = d_max * 10f64.powf(-PSD_DECADES);
    let d_min = points
        .iter()
        .fold(d_max, |m, p| if p.1 > 0.0 { m.min(p.1) } else { m })
        .max(d_floor);
    let shown: Vec<(f64, f64)> = points.iter().map(|(f, d)| (*f, d.max(d_min))).collect();
    let mut chart = ChartBuilder::on(area)
        .margin(8)
        .caption(&s.channel, (FONT, 15))
        .x_label_area_size(32)
        .y_label_area_size(78)
        .build_cartesian_2d((f0..f1).log_scale(), (d_min * 0.5..d_max * 3.0).log_scale())
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .x_desc("frequency [Hz]")
        .y_desc(psd_unit(s.unit))
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(|e| e.to_string())?;
    chart
        .draw_series(LineSeries::new(shown, TRACE.stroke_width(1)))
        .map_err(|e| e.to_string())?;
    chart
        .draw_series(s.peaks.iter().map(|p| {
            EmptyElement::at((p.freq_hz, p.density.max(d_min)))
                + Circle::new((0, 0), 4, MARK.filled())
                + Text::new(
                    format!("{:.1}", p.freq_hz),
                    (4, -16),
                    (FONT, 12).into_font().color(&MARK),
                )
        }))
        .map_err(|e| e.to_string())?;
    Ok(())
}

/// The unit of a density of a channel in `unit`: `N²/Hz`, `(rad/s)²/Hz`, `(N m)²/Hz`.
fn psd_unit(unit: &str) -> String {
    if unit.contains(['/', ' ', '^']) {
        format!("PSD [({unit})²/Hz]")
    } else {
        format!("PSD [{unit}²/Hz]")
    }
}

/// `y` against `x` for each pair (`loop_<x>_<y>.svg`), e.g. force against slip.
pub fn loops(rec: &Recording, pairs: &[[String; 2]], dir: &Path) -> Result<Vec<Plot>, SimError> {
    let mut plots = Vec::new();
    for [xn, yn] in pairs {
        let missing =
            |n: &str| SimError::Analysis(format!("output.loops: `{n}` is not a recorded channel"));
        let (x, xu) = rec.get(xn).ok_or_else(|| missing(xn))?;
        let (y, yu) = rec.get(yn).ok_or_else(|| missing(yn))?;
        let file = format!("loop_{}_{}.svg", file_part(xn), file_part(yn));
        svg_file(&dir.join(&file), 1, LOOP_HEIGHT, |areas| {
            let caption = format!("{yn} against {xn}");
            line_panel(
                &areas[0],
                x,
                y,
                &caption,
                &format!("{xn} [{xu}]"),
                &format!("{yn} [{yu}]"),
            )
        })?;
        plots.push(Plot {
            file,
            title: format!("{yn} against {xn}"),
            legend: format!(
                "{yn} plotted against {xn} over the whole run. For a force against a slip \
                 quantity this is the tire's characteristic as driven: a single curve means \
                 quasi-steady behaviour, a loop that opens up shows the lag of the transient \
                 (relaxation-length) dynamics, and its width grows with frequency."
            ),
        });
    }
    Ok(plots)
}

/// A channel name as part of a file name.
fn file_part(name: &str) -> String {
    name.chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect()
}
