//! The paper's Fig. 3 (eight panels: X, Y, Z, psi, theta1, theta2, phi, theta) and Fig. 4 (six
//! panels: end-effector x, y, z, gripper roll, pitch, yaw) from recorded runs, as PNG and SVG:
//! desired dashed, one colour per controller, pick and place instants marked, axes labelled
//! with units.

use crate::run::{RunRecord, Sample};
use crate::simulation::PayloadAction;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// Where the figures look for a TrueType font (Debian's fonts-dejavu-core); `QMS_FONT`
/// overrides.
pub const FONT_CANDIDATES: [&str; 3] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
];

static FONT: OnceLock<Result<(), String>> = OnceLock::new();

fn ensure_font() -> Result<(), String> {
    FONT.get_or_init(|| {
        let candidates: Vec<PathBuf> = std::env::var_os("QMS_FONT")
            .map(PathBuf::from)
            .into_iter()
            .chain(FONT_CANDIDATES.iter().map(PathBuf::from))
            .collect();
        for path in &candidates {
            if let Ok(bytes) = std::fs::read(path) {
                let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
                return plotters::style::register_font("sans-serif", FontStyle::Normal, bytes)
                    .map_err(|_| format!("{} is not a usable TrueType font", path.display()));
            }
        }
        Err(format!(
            "figures need a TrueType font and none was found (looked at {}); install Debian's \
             fonts-dejavu-core or point QMS_FONT at a .ttf file",
            candidates
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ))
    })
    .clone()
}

/// One panel: a title, a unit, and how to read desired and actual values from a sample.
struct Panel {
    title: &'static str,
    unit: &'static str,
    desired: fn(&Sample) -> f64,
    actual: fn(&Sample) -> f64,
}

const COLOURS: [RGBColor; 3] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
];

fn fig3_panels() -> Vec<Panel> {
    vec![
        Panel {
            title: "a) X",
            unit: "m",
            desired: |s| s.q_desired[0],
            actual: |s| s.q[0],
        },
        Panel {
            title: "b) Y",
            unit: "m",
            desired: |s| s.q_desired[1],
            actual: |s| s.q[1],
        },
        Panel {
            title: "c) Z",
            unit: "m",
            desired: |s| s.q_desired[2],
            actual: |s| s.q[2],
        },
        Panel {
            title: "d) psi",
            unit: "rad",
            desired: |s| s.q_desired[5],
            actual: |s| s.q[5],
        },
        Panel {
            title: "e) theta1",
            unit: "rad",
            desired: |s| s.q_desired[6],
            actual: |s| s.q[6],
        },
        Panel {
            title: "f) theta2",
            unit: "rad",
            desired: |s| s.q_desired[7],
            actual: |s| s.q[7],
        },
        Panel {
            title: "g) phi",
            unit: "rad",
            desired: |s| s.q_desired[3],
            actual: |s| s.q[3],
        },
        Panel {
            title: "h) theta",
            unit: "rad",
            desired: |s| s.q_desired[4],
            actual: |s| s.q[4],
        },
    ]
}

fn fig4_panels() -> Vec<Panel> {
    vec![
        Panel {
            title: "a) end-effector x",
            unit: "m",
            desired: |s| s.ee_desired[0],
            actual: |s| s.ee[0],
        },
        Panel {
            title: "b) end-effector y",
            unit: "m",
            desired: |s| s.ee_desired[1],
            actual: |s| s.ee[1],
        },
        Panel {
            title: "c) end-effector z",
            unit: "m",
            desired: |s| s.ee_desired[2],
            actual: |s| s.ee[2],
        },
        Panel {
            title: "d) gripper roll",
            unit: "rad",
            desired: |s| s.ee_desired[3],
            actual: |s| s.ee[3],
        },
        Panel {
            title: "e) gripper pitch",
            unit: "rad",
            desired: |s| s.ee_desired[4],
            actual: |s| s.ee[4],
        },
        Panel {
            title: "f) gripper yaw",
            unit: "rad",
            desired: |s| s.ee_desired[5],
            actual: |s| s.ee[5],
        },
    ]
}

type DrawResult<T> = Result<T, Box<dyn std::error::Error>>;

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
    runs: &[RunRecord],
    stride: usize,
) -> DrawResult<()>
where
    DB::ErrorType: 'static,
{
    let t_max = runs
        .iter()
        .filter_map(|r| r.samples.last())
        .map(|s| s.time_s)
        .fold(1.0, f64::max);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for r in runs {
        for s in &r.samples {
            for v in [(panel.desired)(s), (panel.actual)(s)] {
                if v.is_finite() {
                    lo = lo.min(v);
                    hi = hi.max(v);
                }
            }
        }
    }
    if !lo.is_finite() {
        (lo, hi) = (-1.0, 1.0);
    }
    let pad = ((hi - lo) * 0.08).max(1e-3);
    let (lo, hi) = (lo - pad, hi + pad);
    let mut chart = ChartBuilder::on(area)
        .caption(panel.title, ("sans-serif", 20))
        .margin(8)
        .x_label_area_size(36)
        .y_label_area_size(62)
        .build_cartesian_2d(0.0..t_max, lo..hi)?;
    chart
        .configure_mesh()
        .x_desc("time (s)")
        .y_desc(panel.unit)
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 15))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    // Pick and place instants (from the first run's event log).
    if let Some(r) = runs.first() {
        for ev in &r.events {
            let label = match ev.action {
                PayloadAction::Pick { .. } => "pick",
                PayloadAction::Place => "place",
            };
            let style = RGBColor(120, 120, 120).stroke_width(1);
            chart.draw_series(std::iter::once(PathElement::new(
                vec![(ev.time_s, lo), (ev.time_s, hi)],
                style,
            )))?;
            chart.draw_series(std::iter::once(Text::new(
                label,
                (ev.time_s + t_max * 0.005, hi - (hi - lo) * 0.04),
                ("sans-serif", 12).into_font().color(&RGBColor(90, 90, 90)),
            )))?;
        }
    }
    for (k, r) in runs.iter().enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        let pts: Vec<(f64, f64)> = r
            .samples
            .iter()
            .step_by(stride)
            .map(|s| (s.time_s, (panel.actual)(s)))
            .collect();
        chart.draw_series(LineSeries::new(pts, colour.stroke_width(2)))?;
        // Desired, dashed: 0.6 s drawn, 0.4 s left out. For phi and theta each controller has
        // its own desired (its X/Y laws'); for the rest it is the same, drawn once.
        let own_desired = panel.title.ends_with("phi") || panel.title.ends_with("theta");
        if k == 0 || own_desired {
            let dash_colour = if own_desired {
                colour.mix(0.7)
            } else {
                BLACK.mix(0.8)
            };
            let mut dash: Vec<(f64, f64)> = Vec::new();
            for s in r.samples.iter().step_by(stride) {
                let phase = s.time_s % 1.0;
                if phase < 0.6 {
                    dash.push((s.time_s, (panel.desired)(s)));
                } else if !dash.is_empty() {
                    chart.draw_series(LineSeries::new(
                        std::mem::take(&mut dash),
                        dash_colour.stroke_width(2),
                    ))?;
                }
            }
            if !dash.is_empty() {
                chart.draw_series(LineSeries::new(dash, dash_colour.stroke_width(2)))?;
            }
        }
    }
    Ok(())
}

fn draw_figure<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    title: &str,
    panels: &[Panel],
    cols: usize,
    runs: &[RunRecord],
) -> DrawResult<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let (head, body) = root.split_vertically(64);
    head.draw(&Text::new(title, (20, 8), ("sans-serif", 24)))?;
    // The legend, once for all panels.
    let mut x = 20;
    for (k, r) in runs.iter().enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        head.draw(&PathElement::new(
            vec![(x, 48), (x + 30, 48)],
            colour.stroke_width(3),
        ))?;
        head.draw(&Text::new(
            r.kind.name().to_uppercase(),
            (x + 36, 40),
            ("sans-serif", 16),
        ))?;
        x += 130;
    }
    for (i, (x0, x1)) in [(0, 8), (12, 20), (24, 30)].iter().enumerate() {
        let _ = i;
        head.draw(&PathElement::new(
            vec![(x + x0, 48), (x + x1, 48)],
            BLACK.stroke_width(2),
        ))?;
    }
    head.draw(&Text::new(
        "desired (dashed; for phi and theta, each controller's own)",
        (x + 36, 40),
        ("sans-serif", 16),
    ))?;
    head.draw(&PathElement::new(
        vec![(x + 560, 40), (x + 560, 56)],
        RGBColor(120, 120, 120).stroke_width(1),
    ))?;
    head.draw(&Text::new(
        "payload pick / place",
        (x + 568, 40),
        ("sans-serif", 16),
    ))?;
    let rows = panels.len().div_ceil(cols);
    let areas = body.split_evenly((rows, cols));
    let n = runs.iter().map(|r| r.samples.len()).max().unwrap_or(1);
    let stride = (n / 2500).max(1);
    for (area, panel) in areas.iter().zip(panels) {
        draw_panel(area, panel, runs, stride)?;
    }
    root.present()?;
    Ok(())
}

/// Write `fig3.png`, `fig3.svg`, `fig4.png`, `fig4.svg` into `dir`. Returns the paths.
pub fn write_figures(
    dir: &Path,
    scenario_name: &str,
    runs: &[RunRecord],
) -> Result<Vec<PathBuf>, String> {
    ensure_font()?;
    let mut written = Vec::new();
    struct Job {
        stem: &'static str,
        title: String,
        panels: Vec<Panel>,
        size: (u32, u32),
    }
    let jobs = [
        Job {
            stem: "fig3",
            title: format!("Fig. 3: quadrotor and joint variables, {scenario_name}"),
            panels: fig3_panels(),
            size: (1400, 1800),
        },
        Job {
            stem: "fig4",
            title: format!("Fig. 4: end-effector position and gripper angles, {scenario_name}"),
            panels: fig4_panels(),
            size: (1400, 1400),
        },
    ];
    for job in jobs {
        let png = dir.join(format!("{}.png", job.stem));
        let svg = dir.join(format!("{}.svg", job.stem));
        draw_figure(
            BitMapBackend::new(&png, job.size).into_drawing_area(),
            &job.title,
            &job.panels,
            2,
            runs,
        )
        .map_err(|e| format!("{}: {e}", png.display()))?;
        draw_figure(
            SVGBackend::new(&svg, job.size).into_drawing_area(),
            &job.title,
            &job.panels,
            2,
            runs,
        )
        .map_err(|e| format!("{}: {e}", svg.display()))?;
        written.push(png);
        written.push(svg);
    }
    Ok(written)
}
