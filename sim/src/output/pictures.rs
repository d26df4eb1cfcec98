//! PNG pictures: the particles coloured by speed (thesis figures 4.4, 6.5) or by pressure, the
//! moment on the object over time (figure 4.6) and the per-cell moments (figure 4.5).

use super::axes::{quiet_corner, tick_label, value_label};
use crate::result::SimResult;
use crate::solver::{PointKind, Snapshot};
use crate::units::Real;
use crate::Solver;
use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

/// DejaVu Sans (Bitstream Vera licence, `sim/assets/DejaVuSans-LICENSE.txt`), embedded so that
/// labels render the same on every machine, fonts installed or not.
const FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");

/// Registers the embedded font with plotters (once); every picture calls it.
pub fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        if plotters::style::register_font("sans-serif", FontStyle::Normal, FONT).is_err() {
            tracing::warn!("embedded font rejected; pictures will lack labels");
        }
    });
}

fn io_err(e: impl std::fmt::Display) -> std::io::Error {
    std::io::Error::other(e.to_string())
}

/// Writes `particles.png`, `pressure.png`, `moment.png` and (with an object) `cell_moments.png`.
pub fn write_pictures(dir: &Path, sim: &dyn Solver, result: &SimResult) -> std::io::Result<()> {
    draw_state(&dir.join("particles.png"), sim, Field::Speed)?;
    draw_state(&dir.join("pressure.png"), sim, Field::Pressure)?;
    draw_moment(&dir.join("moment.png"), result).map_err(io_err)?;
    if !result.cell_moments.is_empty() {
        draw_cell_moments(&dir.join("cell_moments.png"), result).map_err(io_err)?;
    }
    Ok(())
}

/// Draws the run's state now, the whole tank with its walls, the fluid coloured by `field`.
pub fn draw_state(path: &Path, sim: &dyn Solver, field: Field) -> std::io::Result<()> {
    register_font();
    let snap = sim.snapshot();
    let tank = sim.scene().tank;
    let pad = 3.0 * sim.scene().spacing;
    let (lo, hi) = ((-pad, -pad), (tank.width + pad, tank.height + pad));
    draw_particles_in(path, &snap, field, lo, hi).map_err(io_err)
}

/// What colours the fluid particles.
#[derive(Clone, Copy, PartialEq)]
pub enum Field {
    Speed,
    Pressure,
}

/// Blue (0) through cyan, green and yellow to red (1), like the thesis's contour plots.
pub(super) fn jet(x: Real) -> RGBColor {
    let x = x.clamp(0.0, 1.0);
    let f = |c: Real| ((1.5 - (4.0 * x - c).abs()).clamp(0.0, 1.0) * 255.0) as u8;
    RGBColor(f(3.0), f(2.0), f(1.0))
}

pub(super) type DrawResult = Result<(), Box<dyn std::error::Error>>;

/// Draws the particles (or grid cells) of a snapshot inside the box `lo..hi` (m): the fluid
/// coloured by `field`, walls grey, the object black and the hand red.
pub fn draw_particles_in(
    path: &Path,
    snap: &Snapshot,
    field: Field,
    lo_corner: (Real, Real),
    hi_corner: (Real, Real),
) -> DrawResult {
    let (bw, bh) = (hi_corner.0 - lo_corner.0, hi_corner.1 - lo_corner.1);
    let px_per_m = 900.0 / bw.max(bh);
    let w = (bw * px_per_m) as u32 + 190;
    let h = (bh * px_per_m) as u32 + 60;
    let root = BitMapBackend::new(path, (w, h)).into_drawing_area();
    root.fill(&WHITE)?;
    let (plot, bar) = root.split_horizontally(w - 140);
    let fluid: Vec<usize> = (0..snap.kind.len())
        .filter(|k| snap.kind[*k] == PointKind::Fluid)
        .collect();
    let values: Vec<Real> = fluid
        .iter()
        .map(|k| match field {
            Field::Speed => snap.velocity[*k].length(),
            Field::Pressure => snap.pressure[*k],
        })
        .collect();
    let (lo, hi) = match field {
        Field::Speed => (0.0, values.iter().cloned().fold(1e-9, Real::max)),
        Field::Pressure => {
            let m = values.iter().map(|p| p.abs()).fold(1e-9, Real::max);
            (-m, m)
        }
    };
    let title = match field {
        Field::Speed => format!("speed, t = {:.3} s", snap.time),
        Field::Pressure => format!("gauge pressure, t = {:.3} s", snap.time),
    };
    let mut chart = ChartBuilder::on(&plot)
        .caption(title, ("sans-serif", 22))
        .margin(10)
        .x_label_area_size(30)
        .y_label_area_size(45)
        .build_cartesian_2d(lo_corner.0..hi_corner.0, lo_corner.1..hi_corner.1)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("x (m)")
        .y_desc("y (m)")
        .label_style(("sans-serif", 14))
        .draw()?;
    let radius = ((0.5 * snap.spacing * px_per_m).round() as i32).max(1);
    let half = 0.5 * snap.spacing;
    let scale = |v: Real| (v - lo) / (hi - lo);
    let inside = |p: &crate::units::Vec2| {
        p.x > lo_corner.0 && p.y > lo_corner.1 && p.x < hi_corner.0 && p.y < hi_corner.1
    };
    let colour = |k: usize, value: Real| match snap.kind[k] {
        PointKind::Fluid => jet(scale(value)),
        PointKind::Wall => RGBColor(150, 150, 150),
        PointKind::Object => BLACK,
        PointKind::Hand => RGBColor(200, 0, 0),
    };
    let solid: Vec<usize> = (0..snap.kind.len())
        .filter(|k| snap.kind[*k] != PointKind::Fluid)
        .collect();
    let points = fluid
        .iter()
        .zip(&values)
        .map(|(k, v)| (*k, *v))
        .chain(solid.iter().map(|k| (*k, 0.0)))
        .filter(|(k, _)| inside(&snap.position[*k]));
    if snap.cells {
        chart.draw_series(points.map(|(k, v)| {
            let p = snap.position[k];
            Rectangle::new(
                [(p.x - half, p.y - half), (p.x + half, p.y + half)],
                colour(k, v).filled(),
            )
        }))?;
    } else {
        chart.draw_series(points.map(|(k, v)| {
            let p = snap.position[k];
            Circle::new((p.x, p.y), radius, colour(k, v).filled())
        }))?;
    }
    let unit = if field == Field::Speed { "m/s" } else { "Pa" };
    colour_bar(&bar, unit, (lo, hi), jet)?;
    root.present()?;
    Ok(())
}

/// A vertical colour bar over `lo..hi` in `area`, labelled with `unit`, `colour` mapping 0..1.
pub(super) fn colour_bar(
    area: &DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>,
    unit: &str,
    (lo, hi): (Real, Real),
    colour: fn(Real) -> RGBColor,
) -> DrawResult {
    let mut cb = ChartBuilder::on(area)
        .margin_top(40)
        .margin_bottom(40)
        .margin_right(10)
        .y_label_area_size(85)
        .caption(unit, ("sans-serif", 16))
        .build_cartesian_2d(0.0..1.0, lo..hi)?;
    cb.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_labels(8)
        .y_label_style(("sans-serif", 14))
        .y_label_formatter(&|v| tick_label(*v, lo, hi))
        .draw()?;
    let n = 100;
    cb.draw_series((0..n).map(|k| {
        let a = lo + (hi - lo) * k as Real / n as Real;
        let b = lo + (hi - lo) * (k + 1) as Real / n as Real;
        Rectangle::new(
            [(0.0, a), (1.0, b)],
            colour((k as Real + 0.5) / n as Real).filled(),
        )
    }))?;
    Ok(())
}

fn span(values: &[Real]) -> (Real, Real) {
    let lo = values.iter().cloned().fold(0.0, Real::min);
    let hi = values.iter().cloned().fold(0.0, Real::max);
    let pad = 0.05 * (hi - lo).max(1e-12);
    (lo - pad, hi + pad)
}

pub fn draw_moment(path: &Path, r: &SimResult) -> DrawResult {
    let root = BitMapBackend::new(path, (900, 500)).into_drawing_area();
    root.fill(&WHITE)?;
    let s = &r.series;
    let t_end = s.t.last().copied().unwrap_or(1.0).max(1e-9);
    let (lo, hi) = span(&s.moment_z);
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "moment on the object about its centre of gravity",
            ("sans-serif", 22),
        )
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(80)
        .build_cartesian_2d(0.0..t_end, lo..hi)?;
    chart
        .configure_mesh()
        .x_desc("t (s)")
        .y_desc("M_z (N m / m)")
        .y_label_formatter(&|v| tick_label(*v, lo, hi))
        .draw()?;
    let w0 = t_end - r.resolution.moment_window_s;
    chart.draw_series(std::iter::once(Rectangle::new(
        [(w0, lo), (t_end, hi)],
        RGBColor(255, 235, 200).filled(),
    )))?;
    chart
        .draw_series(LineSeries::new(
            s.t.iter().cloned().zip(s.moment_z.iter().cloned()),
            BLUE.stroke_width(2),
        ))?
        .label("M_z")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
    chart
        .draw_series(LineSeries::new(
            [(w0, r.moment_z), (t_end, r.moment_z)],
            RED.stroke_width(3),
        ))?
        .label(format!("window average {}", value_label(r.moment_z)))
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
    chart.draw_series(LineSeries::new([(0.0, 0.0), (t_end, 0.0)], BLACK.mix(0.4)))?;
    let curve = s.t.iter().cloned().zip(s.moment_z.iter().cloned());
    chart
        .configure_series_labels()
        .position(quiet_corner(curve, (0.0, t_end), (lo, hi)))
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    Ok(())
}

pub fn draw_cell_moments(path: &Path, r: &SimResult) -> DrawResult {
    let root = BitMapBackend::new(path, (900, 500)).into_drawing_area();
    root.fill(&WHITE)?;
    let m = &r.cell_moments;
    let (lo, hi) = span(m);
    let n = m.len();
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "moment of each surface cell (cell order of thesis table 4.1)",
            ("sans-serif", 20),
        )
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(80)
        .build_cartesian_2d(0.5..n as Real + 0.5, lo..hi)?;
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_labels(n.min(32))
        .x_label_formatter(&|x| format!("{}", x.round() as usize))
        .x_desc("cell")
        .y_desc("M (N m / m)")
        .y_label_formatter(&|v| tick_label(*v, lo, hi))
        .draw()?;
    chart.draw_series(m.iter().enumerate().map(|(k, v)| {
        let colour = if *v >= 0.0 {
            RGBColor(40, 110, 200)
        } else {
            RGBColor(210, 70, 50)
        };
        Rectangle::new(
            [(k as Real + 0.1, 0.0), (k as Real + 0.9, *v)],
            colour.filled(),
        )
    }))?;
    root.present()?;
    Ok(())
}

/// A log-log chart of relative error (`y_desc`) against wall time over the given ranges, its
/// mesh drawn: the frame of the accuracy plots.
fn error_against_time<'a, 'b>(
    root: &'a DrawingArea<BitMapBackend<'b>, plotters::coord::Shift>,
    caption: impl AsRef<str>,
    y_desc: &str,
    (tmin, tmax): (Real, Real),
    (floor, emax): (Real, Real),
) -> Result<
    ChartContext<'a, BitMapBackend<'b>, Cartesian2d<LogCoord<Real>, LogCoord<Real>>>,
    Box<dyn std::error::Error>,
> {
    let mut chart = ChartBuilder::on(root)
        .caption(caption.as_ref(), ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d((tmin..tmax).log_scale(), (floor..emax).log_scale())?;
    // Log axes over a narrow range put ticks between the decades, whose values print with
    // every digit of their rounding.
    let short = |v: &Real| format!("{}", (*v * 1e4).round() / 1e4);
    chart
        .configure_mesh()
        .x_desc("wall time (s)")
        .y_desc(y_desc)
        .x_label_formatter(&short)
        .y_label_formatter(&short)
        .label_style(("sans-serif", 14))
        .draw()?;
    Ok(chart)
}

/// Log-log plot of each run's relative error against its wall time (the accuracy study).
pub fn draw_study(path: &Path, report: &crate::study::StudyReport) -> DrawResult {
    register_font();
    let root = BitMapBackend::new(path, (900, 600)).into_drawing_area();
    root.fill(&WHITE)?;
    let floor = 1e-4;
    // The spacing ladder is the first run of each spacing; later rows vary the CFL.
    let ladder_cfl = report.rows.first().map_or(0.0, |r| r.cfl);
    let pts =
        |f: &dyn Fn(&crate::study::StudyRow) -> Real, ladder: bool| -> Vec<(Real, Real, String)> {
            report
                .rows
                .iter()
                .filter(|r| (r.cfl == ladder_cfl) == ladder)
                .filter(|r| r.rel_error_mean > 0.0 || r.rel_error > 0.0)
                .map(|r| {
                    let label = if ladder {
                        format!("{}", r.spacing)
                    } else {
                        format!("cfl {}", r.cfl)
                    };
                    (r.wall_time_s.max(1e-3), f(r).max(floor), label)
                })
                .collect()
        };
    let mean = pts(&|r| r.rel_error_mean, true);
    let end = pts(&|r| r.rel_error, true);
    let mean_cfl = pts(&|r| r.rel_error_mean, false);
    let end_cfl = pts(&|r| r.rel_error, false);
    let tmax = report
        .rows
        .iter()
        .map(|r| r.wall_time_s)
        .fold(1.0, Real::max)
        * 2.0;
    let tmin = report
        .rows
        .iter()
        .map(|r| r.wall_time_s)
        .fold(Real::INFINITY, Real::min)
        .max(1e-3)
        / 2.0;
    let emax = mean
        .iter()
        .chain(&end)
        .chain(&mean_cfl)
        .chain(&end_cfl)
        .map(|p| p.1)
        .fold(0.1, Real::max)
        * 2.0;
    let mut chart = error_against_time(
        &root,
        "what accuracy costs: error of the moment against wall time",
        "relative error vs finest run",
        (tmin, tmax),
        (floor, emax),
    )?;
    for (data, colour, label) in [
        (&mean, BLUE, "mean moment over [0, t_common]"),
        (&end, RED, "moment_z (end window)"),
    ] {
        chart
            .draw_series(LineSeries::new(
                data.iter().map(|p| (p.0, p.1)),
                colour.stroke_width(2),
            ))?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
        chart.draw_series(
            data.iter()
                .map(|p| Circle::new((p.0, p.1), 4, colour.filled())),
        )?;
        chart.draw_series(
            data.iter()
                .map(|p| Text::new(p.2.clone(), (p.0, p.1 * 1.15), ("sans-serif", 13))),
        )?;
    }
    for (data, colour) in [(&mean_cfl, BLUE), (&end_cfl, RED)] {
        chart.draw_series(
            data.iter()
                .map(|p| TriangleMarker::new((p.0, p.1), 6, colour.filled())),
        )?;
        chart.draw_series(
            data.iter()
                .map(|p| Text::new(p.2.clone(), (p.0, p.1 * 0.8), ("sans-serif", 12))),
        )?;
    }
    let log_points = mean.iter().chain(&end).map(|p| (p.0.log10(), p.1.log10()));
    chart
        .configure_series_labels()
        .position(quiet_corner(
            log_points,
            (tmin.log10(), tmax.log10()),
            (floor.log10(), emax.log10()),
        ))
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    Ok(())
}

/// Both methods' accuracy against wall time in one plot: the relative error of the mean moment
/// (against the comparison's common reference) of every run, one line per method.
pub fn draw_comparison(path: &Path, c: &crate::study::Comparison) -> DrawResult {
    register_font();
    let root = BitMapBackend::new(path, (900, 600)).into_drawing_area();
    root.fill(&WHITE)?;
    let floor = 1e-4;
    let tmin = c
        .rows
        .iter()
        .map(|r| r.wall_time_s)
        .fold(Real::INFINITY, Real::min)
        .max(1e-3)
        / 2.0;
    let tmax = c.rows.iter().map(|r| r.wall_time_s).fold(1.0, Real::max) * 2.0;
    let emax = c
        .rows
        .iter()
        .map(|r| r.rel_error_mean.max(r.rel_error))
        .fold(0.1, Real::max)
        * 2.0;
    let mut chart = error_against_time(
        &root,
        "what accuracy costs, per method: error against the converged grid",
        "relative error vs finest grid run",
        (tmin, tmax),
        (floor, emax),
    )?;
    let methods: Vec<String> = {
        let mut m: Vec<String> = c.rows.iter().map(|r| r.method.clone()).collect();
        m.dedup();
        m
    };
    let palette = [BLUE, RED, GREEN, MAGENTA];
    for (k, m) in methods.iter().enumerate() {
        let colour = palette[k % palette.len()];
        // The spacing ladder as lines (the reference itself, at zero error, left out); runs that
        // vary the CFL as open circles.
        let ladder: Vec<&crate::study::ComparisonRow> = c
            .rows
            .iter()
            .filter(|r| &r.method == m && r.ladder && (r.rel_error_mean > 0.0 || r.rel_error > 0.0))
            .collect();
        let cfl_runs: Vec<&crate::study::ComparisonRow> = c
            .rows
            .iter()
            .filter(|r| &r.method == m && !r.ladder)
            .collect();
        chart.draw_series(cfl_runs.iter().map(|r| {
            Circle::new(
                (r.wall_time_s.max(1e-3), r.rel_error_mean.max(floor)),
                6,
                colour.stroke_width(1),
            )
        }))?;
        for (style, label, f) in [
            (
                0,
                "mean moment",
                (|r: &crate::study::ComparisonRow| r.rel_error_mean)
                    as fn(&crate::study::ComparisonRow) -> Real,
            ),
            (1, "moment_z", |r: &crate::study::ComparisonRow| r.rel_error),
        ] {
            let pts: Vec<(Real, Real)> = ladder
                .iter()
                .map(|r| (r.wall_time_s.max(1e-3), f(r).max(floor)))
                .collect();
            let stroke = if style == 0 {
                colour.stroke_width(2)
            } else {
                colour.stroke_width(1)
            };
            chart
                .draw_series(LineSeries::new(pts.clone(), stroke))?
                .label(format!("{m}: {label}"))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
            chart.draw_series(pts.iter().map(|p| Circle::new(*p, 4, colour.filled())))?;
        }
        chart.draw_series(ladder.iter().map(|r| {
            Text::new(
                format!("{}", r.spacing),
                (r.wall_time_s.max(1e-3), r.rel_error_mean.max(floor)),
                ("sans-serif", 12),
            )
        }))?;
    }
    let log_points = c.rows.iter().map(|r| {
        (
            r.wall_time_s.max(1e-3).log10(),
            r.rel_error_mean.max(floor).log10(),
        )
    });
    chart
        .configure_series_labels()
        .position(quiet_corner(
            log_points,
            (tmin.log10(), tmax.log10()),
            (floor.log10(), emax.log10()),
        ))
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .draw()?;
    root.present()?;
    Ok(())
}

/// The two-way study on a log-log plot: each run's error against the converged estimate
/// against its wall time, one line per CFL number along the cell ladder, the runs of the scene
/// moved within a cell as grey crosses, and the estimate's relative uncertainty as a dashed
/// floor.
pub fn draw_convergence(path: &Path, report: &crate::convergence::ConvergenceReport) -> DrawResult {
    register_font();
    let root = BitMapBackend::new(path, (900, 600)).into_drawing_area();
    root.fill(&WHITE)?;
    let floor = 1e-4;
    let mut cfls: Vec<Real> = report.rows.iter().map(|r| r.cfl).collect();
    cfls.sort_by(|a, b| b.total_cmp(a));
    cfls.dedup();
    let times = report.rows.iter().map(|r| r.wall_time_s.max(1e-3));
    let tmax = times.clone().fold(1.0, Real::max) * 2.0;
    let tmin = times.fold(Real::INFINITY, Real::min) / 2.0;
    let emax = report.rows.iter().map(|r| r.rel_error).fold(0.1, Real::max) * 2.0;
    let band = report.estimate.uncertainty / report.estimate.value.abs().max(1e-300);
    let mut chart = error_against_time(
        &root,
        format!("{}: error against the converged estimate", report.scene),
        "relative error of the mean moment",
        (tmin, tmax),
        (floor, emax),
    )?;
    let palette = [BLUE, RED, GREEN, MAGENTA, CYAN, BLACK];
    for (k, c) in cfls.iter().enumerate() {
        let colour = palette[k % palette.len()];
        let pts: Vec<(Real, Real, String)> = report
            .rows
            .iter()
            .filter(|r| r.cfl == *c && r.offset == 0.0)
            .map(|r| {
                (
                    r.wall_time_s.max(1e-3),
                    r.rel_error.max(floor),
                    format!("{}", r.spacing),
                )
            })
            .collect();
        chart
            .draw_series(LineSeries::new(
                pts.iter().map(|p| (p.0, p.1)),
                colour.stroke_width(2),
            ))?
            .label(format!("CFL {c}"))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
        chart.draw_series(
            pts.iter()
                .map(|p| Circle::new((p.0, p.1), 4, colour.filled())),
        )?;
        chart.draw_series(
            pts.iter()
                .map(|p| Text::new(p.2.clone(), (p.0, p.1 * 1.15), ("sans-serif", 12))),
        )?;
    }
    let moved: Vec<(Real, Real)> = report
        .rows
        .iter()
        .filter(|r| r.offset != 0.0)
        .map(|r| (r.wall_time_s.max(1e-3), r.rel_error.max(floor)))
        .collect();
    if !moved.is_empty() {
        let grey = RGBColor(120, 120, 120);
        chart
            .draw_series(
                moved
                    .iter()
                    .map(|p| Cross::new(*p, 4, grey.stroke_width(1))),
            )?
            .label(match report.placements_move {
                crate::convergence::PlacementMove::Hand => {
                    "the hand moved within a cell (detrended)"
                }
                crate::convergence::PlacementMove::Grid => "the grid shifted under the scene",
            })
            .legend(move |(x, y)| Cross::new((x + 10, y), 4, grey.stroke_width(1)));
    }
    if band > floor {
        chart
            .draw_series(DashedLineSeries::new(
                [(tmin, band), (tmax, band)],
                6,
                4,
                BLACK.stroke_width(1),
            ))?
            .label("uncertainty of the estimate")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    Ok(())
}
