//! PNG pictures of a 3D run, like thesis figures 5.7-5.8: the speed on two slices through the
//! object at the run's end, and the moment of each face cell on the box's six faces.

use super::axes::value_label;
use super::pictures::{colour_bar, jet, register_font, DrawResult};
use crate::grid::{Flow3dSnapshot, Grid3dResult};
use crate::units::Real;
use plotters::prelude::*;
use std::path::Path;

/// Blue (0) through white (0.5) to red (1): a signed value's colour, zero white.
fn diverging(x: Real) -> RGBColor {
    let x = x.clamp(0.0, 1.0);
    let towards = |a: u8, t: Real| (255.0 + (a as Real - 255.0) * t) as u8;
    if x < 0.5 {
        let t = 1.0 - 2.0 * x;
        RGBColor(towards(40, t), towards(90, t), towards(200, t))
    } else {
        let t = 2.0 * x - 1.0;
        RGBColor(towards(200, t), towards(50, t), towards(40, t))
    }
}

/// One slice of the cells: the plane normal to `axis` through cell layer `layer`, drawn with
/// `across` horizontal and `up` vertical.
struct Slice {
    axis: usize,
    layer: usize,
    across: usize,
    up: usize,
}

const AXIS_NAMES: [&str; 3] = ["x", "y", "z"];

/// The speed on the slices through `centre` normal to z (the x-y plane, which holds the
/// approach) and to x (the z-y plane), solids black, one colour scale for both.
pub fn draw_speed_slices(path: &Path, flow: &Flow3dSnapshot, centre: [Real; 3]) -> DrawResult {
    register_font();
    let layer = |a: usize| {
        let k = ((centre[a] - flow.origin[a]) / flow.spacing[a] - 0.5).round();
        (k.max(0.0) as usize).min(flow.cells[a] - 1)
    };
    let slices = [
        Slice {
            axis: 2,
            layer: layer(2),
            across: 0,
            up: 1,
        },
        Slice {
            axis: 0,
            layer: layer(0),
            across: 2,
            up: 1,
        },
    ];
    let index = |p: [usize; 3]| p[0] + flow.cells[0] * (p[1] + flow.cells[1] * p[2]);
    let speed = |k: usize| flow.velocity[k].iter().map(|v| v * v).sum::<Real>().sqrt();
    let top = (0..flow.velocity.len())
        .filter(|&k| flow.solid_distance[k] >= 0.0)
        .map(speed)
        .fold(1e-9, Real::max);
    let root = BitMapBackend::new(path, (1400, 720)).into_drawing_area();
    root.fill(&WHITE)?;
    let (plots, bar) = root.split_horizontally(1260);
    let panels = plots.split_evenly((1, 2));
    for (slice, panel) in slices.iter().zip(&panels) {
        let (a, u) = (slice.across, slice.up);
        let extent = |b: usize| {
            let lo = flow.origin[b];
            lo..lo + flow.cells[b] as Real * flow.spacing[b]
        };
        let at = flow.origin[slice.axis] + (slice.layer as Real + 0.5) * flow.spacing[slice.axis];
        let mut chart = ChartBuilder::on(panel)
            .caption(
                format!(
                    "speed on {} = {:.3} m, t = {:.3} s",
                    AXIS_NAMES[slice.axis], at, flow.time_s
                ),
                ("sans-serif", 20),
            )
            .margin(12)
            .x_label_area_size(35)
            .y_label_area_size(50)
            .build_cartesian_2d(extent(a), extent(u))?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(format!("{} (m)", AXIS_NAMES[a]))
            .y_desc(format!("{} (m)", AXIS_NAMES[u]))
            .label_style(("sans-serif", 14))
            .draw()?;
        let (ha, hu) = (flow.spacing[a], flow.spacing[u]);
        let cells = (0..flow.cells[u]).flat_map(|j| (0..flow.cells[a]).map(move |i| (i, j)));
        chart.draw_series(cells.map(|(i, j)| {
            let mut p = [0; 3];
            (p[a], p[u], p[slice.axis]) = (i, j, slice.layer);
            let k = index(p);
            let colour = if flow.solid_distance[k] < 0.0 {
                BLACK
            } else {
                jet(speed(k) / top)
            };
            let (x, y) = (
                flow.origin[a] + i as Real * ha,
                flow.origin[u] + j as Real * hu,
            );
            Rectangle::new([(x, y), (x + ha, y + hu)], colour.filled())
        }))?;
    }
    colour_bar(&bar, "m/s", (0.0, top), jet)?;
    root.present()?;
    Ok(())
}

/// The mean moment's component `component` of each of a box's face cells (`r.cell_moments`,
/// `n x n` per face), the six faces side by side: -x, -y, -z above, +x, +y, +z below, each with
/// its first other axis across and its second up, cell (0, 0) at the lower left, as the
/// contract numbers them. Values in uN m, blue negative, red positive.
pub fn draw_face_cell_moments(path: &Path, r: &Grid3dResult, component: usize) -> DrawResult {
    register_font();
    let cells = r.cell_moments.len();
    let n = ((cells / 6) as Real).sqrt().round() as usize;
    if n == 0 || 6 * n * n != cells {
        return Err(format!("{cells} surface cells are not a box's 6 n^2").into());
    }
    let micro: Vec<Real> = r.cell_moments.iter().map(|m| 1e6 * m[component]).collect();
    let top = micro.iter().map(|v| v.abs()).fold(1e-30, Real::max);
    let root = BitMapBackend::new(path, (1300, 820)).into_drawing_area();
    root.fill(&WHITE)?;
    let (title, body) = root.split_vertically(50);
    title.titled(
        &format!(
            "M_{} of each face cell, mean over the run (uN m; total {} uN m, forcing {} uN m)",
            AXIS_NAMES[component],
            value_label(micro.iter().sum()),
            value_label(1e6 * r.mean_moment[component])
        ),
        ("sans-serif", 20),
    )?;
    let (faces, bar) = body.split_horizontally(1160);
    let panels = faces.split_evenly((2, 3));
    let others = [(1, 2), (0, 2), (0, 1)];
    for face in 0..6 {
        let (axis, side) = (face / 2, face % 2);
        let panel = &panels[3 * side + axis];
        let (u, v) = others[axis];
        let mut chart = ChartBuilder::on(panel)
            .caption(
                format!("face {}{}", ["-", "+"][side], AXIS_NAMES[axis]),
                ("sans-serif", 18),
            )
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(30)
            .build_cartesian_2d(0.0..n as Real, 0.0..n as Real)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_labels(0)
            .y_labels(0)
            .x_desc(format!("{} ->", AXIS_NAMES[u]))
            .y_desc(format!("{} ->", AXIS_NAMES[v]))
            .draw()?;
        for row in 0..n {
            for col in 0..n {
                let value = micro[face * n * n + n * row + col];
                let (x, y) = (col as Real, row as Real);
                chart.draw_series(std::iter::once(Rectangle::new(
                    [(x, y), (x + 1.0, y + 1.0)],
                    diverging(0.5 + 0.5 * value / top).filled(),
                )))?;
                // One decimal of a uN m; a cell within half a percent of the largest is 0.
                let label = if value.abs() < 5e-3 * top {
                    "0".to_string()
                } else {
                    format!("{value:.1}")
                };
                chart.draw_series(std::iter::once(Text::new(
                    label,
                    (x + 0.12, y + 0.6),
                    ("sans-serif", 13),
                )))?;
            }
        }
    }
    colour_bar(&bar, "uN m", (-top, top), diverging)?;
    root.present()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Zero is white and the ends are the two hues.
    #[test]
    fn the_diverging_scale_is_white_at_zero() {
        assert_eq!(diverging(0.5), RGBColor(255, 255, 255));
        assert_eq!(diverging(0.0), RGBColor(40, 90, 200));
        assert_eq!(diverging(1.0), RGBColor(200, 50, 40));
    }
}
