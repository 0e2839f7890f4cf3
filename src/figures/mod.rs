//! The paper's Fig. 3 (eight panels: X, Y, Z, psi, theta1, theta2, phi, theta) and Fig. 4 (six
//! panels: end-effector x, y, z, gripper roll, pitch, yaw) from recorded runs, as PNG and SVG:
//! desired dashed, one colour per controller, pick and place instants marked, axes labelled
//! with units.

use crate::run::{FigureTrace, Sample};
use crate::simulation::PayloadAction;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

pub mod sweep;

/// Where the figures look for a TrueType font (Debian's fonts-dejavu-core); `QMS_FONT`
/// overrides.
pub const FONT_CANDIDATES: [&str; 3] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
];

static FONT: OnceLock<Result<(), String>> = OnceLock::new();

pub(crate) fn ensure_font() -> Result<(), String> {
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
/// A shared panel shows what every compared run met (the wind, the pushes, the faults: the
/// same in each run), drawn once in black, without a desired line.
struct Panel {
    title: &'static str,
    unit: &'static str,
    desired: fn(&Sample) -> f64,
    actual: fn(&Sample) -> f64,
    shared: bool,
}

/// The identification figure's colours (the first three of matplotlib's).
const COLOURS: [RGBColor; 3] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
];

/// A run's colour: its controller's ([`crate::control::ControllerKind::colour_rgb`]).
fn colour_of(run: &FigureTrace) -> RGBColor {
    let [r, g, b] = run.kind.colour_rgb();
    RGBColor(r, g, b)
}

fn fig3_panels() -> Vec<Panel> {
    vec![
        Panel {
            title: "a) X",
            unit: "m",
            desired: |s| s.q_desired[0],
            actual: |s| s.q[0],
            shared: false,
        },
        Panel {
            title: "b) Y",
            unit: "m",
            desired: |s| s.q_desired[1],
            actual: |s| s.q[1],
            shared: false,
        },
        Panel {
            title: "c) Z",
            unit: "m",
            desired: |s| s.q_desired[2],
            actual: |s| s.q[2],
            shared: false,
        },
        Panel {
            title: "d) psi",
            unit: "rad",
            desired: |s| s.q_desired[5],
            actual: |s| s.q[5],
            shared: false,
        },
        Panel {
            title: "e) theta1",
            unit: "rad",
            desired: |s| s.q_desired[6],
            actual: |s| s.q[6],
            shared: false,
        },
        Panel {
            title: "f) theta2",
            unit: "rad",
            desired: |s| s.q_desired[7],
            actual: |s| s.q[7],
            shared: false,
        },
        Panel {
            title: "g) phi",
            unit: "rad",
            desired: |s| s.q_desired[3],
            actual: |s| s.q[3],
            shared: false,
        },
        Panel {
            title: "h) theta",
            unit: "rad",
            desired: |s| s.q_desired[4],
            actual: |s| s.q[4],
            shared: false,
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
            shared: false,
        },
        Panel {
            title: "b) end-effector y",
            unit: "m",
            desired: |s| s.ee_desired[1],
            actual: |s| s.ee[1],
            shared: false,
        },
        Panel {
            title: "c) end-effector z",
            unit: "m",
            desired: |s| s.ee_desired[2],
            actual: |s| s.ee[2],
            shared: false,
        },
        Panel {
            title: "d) gripper roll",
            unit: "rad",
            desired: |s| s.ee_desired[3],
            actual: |s| s.ee[3],
            shared: false,
        },
        Panel {
            title: "e) gripper pitch",
            unit: "rad",
            desired: |s| s.ee_desired[4],
            actual: |s| s.ee[4],
            shared: false,
        },
        Panel {
            title: "f) gripper yaw",
            unit: "rad",
            desired: |s| s.ee_desired[5],
            actual: |s| s.ee[5],
            shared: false,
        },
    ]
}

/// The disturbances' figure: the wind at the vehicle, the external force (the pushes), the
/// weakest rotor's effectiveness.
fn disturbance_panels() -> Vec<Panel> {
    fn shared(title: &'static str, unit: &'static str, read: fn(&Sample) -> f64) -> Panel {
        Panel {
            title,
            unit,
            desired: read,
            actual: read,
            shared: true,
        }
    }
    vec![
        shared("a) wind x", "m/s", |s| s.wind_m_s[0]),
        shared("b) wind y", "m/s", |s| s.wind_m_s[1]),
        shared("c) wind z", "m/s", |s| s.wind_m_s[2]),
        shared("d) external force x", "N", |s| s.push_force_n[0]),
        shared("e) external force y", "N", |s| s.push_force_n[1]),
        shared("f) external force z", "N", |s| s.push_force_n[2]),
        shared("g) weakest rotor's effectiveness", "1", |s| {
            s.rotor_effectiveness.iter().copied().fold(1.0, f64::min)
        }),
    ]
}

pub(crate) type DrawResult<T> = Result<T, Box<dyn std::error::Error>>;

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
    runs: &[FigureTrace],
) -> DrawResult<()>
where
    DB::ErrorType: 'static,
{
    let t_max = runs
        .iter()
        .filter_map(|r| r.last.as_ref())
        .map(|s| s.time_s)
        .fold(1.0, f64::max);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    // The traces keep each variable's range over every sample (the panels read fields).
    for r in runs {
        for v in [(panel.desired)(&r.lo), (panel.actual)(&r.lo)] {
            if v.is_finite() {
                lo = lo.min(v);
            }
        }
        for v in [(panel.desired)(&r.hi), (panel.actual)(&r.hi)] {
            if v.is_finite() {
                hi = hi.max(v);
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
        // Room for the last tick label of the time axis ("100.0"), centred on the edge.
        .margin_right(24)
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
    if panel.shared {
        if let Some(r) = runs.first() {
            let pts: Vec<(f64, f64)> = r
                .samples
                .iter()
                .map(|s| (s.time_s, (panel.actual)(s)))
                .collect();
            chart.draw_series(LineSeries::new(pts, BLACK.stroke_width(2)))?;
        }
        return Ok(());
    }
    for (k, r) in runs.iter().enumerate() {
        let colour = colour_of(r);
        let pts: Vec<(f64, f64)> = r
            .samples
            .iter()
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
            for s in &r.samples {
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
    runs: &[FigureTrace],
) -> DrawResult<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let (head, body) = root.split_vertically(64);
    head.draw(&Text::new(title, (20, 8), ("sans-serif", 24)))?;
    if panels.iter().all(|p| p.shared) {
        head.draw(&Text::new(
            "what every compared controller met (one realization of the scenario's seeds); grey: payload pick / place",
            (20, 40),
            ("sans-serif", 16),
        ))?;
        let rows = panels.len().div_ceil(cols);
        for (area, panel) in body.split_evenly((rows, cols)).iter().zip(panels) {
            draw_panel(area, panel, runs)?;
        }
        root.present()?;
        return Ok(());
    }
    // The legend, once for all panels.
    let mut x = 20;
    for r in runs {
        let colour = colour_of(r);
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
    for (area, panel) in areas.iter().zip(panels) {
        draw_panel(area, panel, runs)?;
    }
    root.present()?;
    Ok(())
}

/// [`write_figures`] of one run given as its samples (the app's plot window, a replayed
/// recording): `dir` created if missing; returns what was written, for the user.
pub fn write_sample_figures<'a>(
    dir: &Path,
    scenario_name: &str,
    kind: crate::control::ControllerKind,
    samples: impl ExactSizeIterator<Item = &'a Sample>,
    events: &[crate::simulation::EventRecord],
    disturbed: bool,
) -> Result<String, String> {
    let mut trace = FigureTrace::new(kind, samples.len() as u64);
    for s in samples {
        trace.add(s, events);
    }
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let files = write_figures(dir, scenario_name, &[trace], disturbed)?;
    Ok(format!(
        "wrote {}",
        files
            .iter()
            .map(|f| f.display().to_string())
            .collect::<Vec<_>>()
            .join(", ")
    ))
}

/// Write `fig3.png`, `fig3.svg`, `fig4.png`, `fig4.svg` into `dir`, and with `disturbed`
/// (the run had disturbances) `disturbances.png` and `disturbances.svg`. Returns the paths.
pub fn write_figures(
    dir: &Path,
    scenario_name: &str,
    runs: &[FigureTrace],
    disturbed: bool,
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
    let extra = disturbed.then(|| Job {
        stem: "disturbances",
        title: format!("Disturbances: {scenario_name}"),
        panels: disturbance_panels(),
        size: (1400, 1400),
    });
    for job in jobs.into_iter().chain(extra) {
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

/// The identification figure of one rotor: thrust and moment against speed (data points,
/// the fits through the origin and with an offset), and the residuals of the fits through
/// the origin. Writes `<stem>.png` and `<stem>.svg` into `dir`.
pub fn write_identification_figure(
    dir: &Path,
    stem: &str,
    title: &str,
    points: &[crate::identification::DataPoint],
    fit: &crate::identification::RotorFit,
) -> Result<Vec<PathBuf>, String> {
    ensure_font()?;
    let png = dir.join(format!("{stem}.png"));
    let svg = dir.join(format!("{stem}.svg"));
    draw_identification(
        BitMapBackend::new(&png, (1200, 900)).into_drawing_area(),
        title,
        points,
        fit,
    )
    .map_err(|e| format!("{}: {e}", png.display()))?;
    draw_identification(
        SVGBackend::new(&svg, (1200, 900)).into_drawing_area(),
        title,
        points,
        fit,
    )
    .map_err(|e| format!("{}: {e}", svg.display()))?;
    Ok(vec![png, svg])
}

fn draw_identification<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    title: &str,
    points: &[crate::identification::DataPoint],
    fit: &crate::identification::RotorFit,
) -> DrawResult<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let (head, body) = root.split_vertically(40);
    head.draw(&Text::new(title, (20, 8), ("sans-serif", 22)))?;
    let areas = body.split_evenly((2, 2));
    let w_max = points.iter().map(|p| p.speed_rad_s).fold(1.0, f64::max) * 1.05;
    let panels: [(
        &str,
        &str,
        Vec<f64>,
        &crate::identification::Fit,
        &crate::identification::Fit,
    ); 2] = [
        (
            "thrust F = KF W^2",
            "N",
            points.iter().map(|p| p.thrust_n).collect(),
            &fit.thrust,
            &fit.thrust_with_offset,
        ),
        (
            "drag moment M = KM W^2",
            "N m",
            points.iter().map(|p| p.moment_nm).collect(),
            &fit.moment,
            &fit.moment_with_offset,
        ),
    ];
    for (col, (name, unit, ys, origin, offset)) in panels.iter().enumerate() {
        // Data and fits.
        let y_max = ys.iter().cloned().fold(f64::MIN, f64::max).max(1e-9) * 1.1;
        let y_min = ys.iter().cloned().fold(0.0, f64::min);
        let mut chart = ChartBuilder::on(&areas[col])
            .caption(*name, ("sans-serif", 18))
            .margin(10)
            .margin_right(24)
            .x_label_area_size(36)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..w_max, y_min..y_max)?;
        chart
            .configure_mesh()
            .x_desc("rotor speed (rad/s)")
            .y_desc(*unit)
            .label_style(("sans-serif", 13))
            .draw()?;
        let curve = |f: &crate::identification::Fit| {
            (0..=200)
                .map(|i| {
                    let w = w_max * i as f64 / 200.0;
                    (w, f.coefficient * w * w + f.offset.unwrap_or(0.0))
                })
                .collect::<Vec<_>>()
        };
        chart
            .draw_series(LineSeries::new(curve(origin), COLOURS[0].stroke_width(2)))?
            .label(format!("fit through 0: {:.4e}", origin.coefficient))
            .legend(|(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], COLOURS[0].stroke_width(2))
            });
        chart
            .draw_series(LineSeries::new(curve(offset), COLOURS[2].stroke_width(1)))?
            .label(format!(
                "with offset: {:.4e}, {:+.3e}",
                offset.coefficient,
                offset.offset.unwrap_or(0.0)
            ))
            .legend(|(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], COLOURS[2].stroke_width(1))
            });
        chart
            .draw_series(
                points
                    .iter()
                    .zip(ys)
                    .map(|(p, y)| Circle::new((p.speed_rad_s, *y), 4, COLOURS[1].filled())),
            )?
            .label("measured (step means)")
            .legend(|(x, y)| Circle::new((x + 9, y), 4, COLOURS[1].filled()));
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.9))
            .border_style(RGBColor(200, 200, 200))
            .label_font(("sans-serif", 13))
            .position(SeriesLabelPosition::UpperLeft)
            .draw()?;
        // Residuals.
        let r = &origin.residuals;
        let r_max = r.iter().fold(1e-12, |m: f64, v| m.max(v.abs())) * 1.2;
        let mut chart = ChartBuilder::on(&areas[2 + col])
            .caption(
                format!("residuals of the fit through 0 (R^2 = {:.6})", origin.r2),
                ("sans-serif", 16),
            )
            .margin(10)
            .margin_right(24)
            .x_label_area_size(36)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..w_max, -r_max..r_max)?;
        chart
            .configure_mesh()
            .x_desc("rotor speed (rad/s)")
            .y_desc(*unit)
            .label_style(("sans-serif", 13))
            .draw()?;
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(0.0, 0.0), (w_max, 0.0)],
            BLACK.stroke_width(1),
        )))?;
        chart.draw_series(
            points
                .iter()
                .zip(r)
                .map(|(p, v)| Circle::new((p.speed_rad_s, *v), 4, COLOURS[1].filled())),
        )?;
    }
    root.present()?;
    Ok(())
}
