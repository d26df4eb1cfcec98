//! The tank-size study (issue 34 item 5): how much the closed tank's walls move a 3D scene's
//! moment. The same scene is run in tanks grown (or shrunk) by a margin on every side, the
//! object and the hand moved with the tank's centre so that they keep their places relative to
//! each other and, because the grid centres a cell on the object, to the cells: only the walls
//! move. The moment is extrapolated to an unbounded tank over the three largest tanks by the
//! study's Richardson rule ([`crate::convergence::extrapolate`]) in the inverse of the tank's
//! smallest extent, whose order is held to 1-2: a body's far field confined by walls a distance
//! `L` away decays as `L^-3` (a dipole), so an order capped at 2 puts the unbounded value no
//! nearer than it is and the uncertainty no smaller.

use crate::convergence::{extrapolate, Extrapolation};
use crate::scene::Scene3dSpec;
use crate::units::Real;

/// `spec` in a tank `2 margin` larger along every axis (smaller for a negative margin), the
/// object and the palm moved by `margin` along every axis with the tank's centre.
pub fn with_margin(spec: &Scene3dSpec, margin: Real) -> Scene3dSpec {
    let mut s = spec.clone();
    s.tank.width += 2.0 * margin;
    s.tank.height += 2.0 * margin;
    s.tank.depth += 2.0 * margin;
    if let Some(o) = s.object.as_mut() {
        o.center = o.center.map(|c| c + margin);
    }
    if let Some(h) = s.hand.as_mut() {
        h.palm.position = h.palm.position.map(|p| p + margin);
    }
    s
}

/// One tank's run.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TankRun {
    /// The margin added on every side (m).
    pub margin: Real,
    /// The tank's extent (m).
    pub tank: [Real; 3],
    pub cells: u64,
    /// The mean moment's studied component (in the report's unit).
    pub moment: Real,
    pub wall_time_s: Real,
}

/// The study of one scene at one cell and CFL number.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct TankReport {
    pub scene: String,
    pub unit: String,
    pub spacing: Real,
    pub cfl: Real,
    /// Smallest tank first.
    pub runs: Vec<TankRun>,
    /// The unbounded tank's value from the three largest tanks.
    pub unbounded: Extrapolation,
    /// Each run's relative difference from `unbounded.value`, in the order of `runs`.
    pub rel_error: Vec<Real>,
}

impl TankReport {
    /// Orders `runs` by tank and extrapolates to an unbounded tank; `None` with fewer than three.
    pub fn new(
        scene: &str,
        unit: &str,
        spacing: Real,
        cfl: Real,
        mut runs: Vec<TankRun>,
    ) -> Option<TankReport> {
        runs.sort_by(|a, b| a.margin.total_cmp(&b.margin));
        let n = runs.len();
        if n < 3 {
            return None;
        }
        let size = |r: &TankRun| r.tank.iter().copied().fold(Real::INFINITY, Real::min);
        let last: Vec<&TankRun> = runs[n - 3..].iter().collect();
        let unbounded = extrapolate(
            [
                1.0 / size(last[0]),
                1.0 / size(last[1]),
                1.0 / size(last[2]),
            ],
            [last[0].moment, last[1].moment, last[2].moment],
        );
        let rel_error = runs
            .iter()
            .map(|r| ((r.moment - unbounded.value) / unbounded.value).abs())
            .collect();
        Some(TankReport {
            scene: scene.into(),
            unit: unit.into(),
            spacing,
            cfl,
            runs,
            unbounded,
            rel_error,
        })
    }

    /// The smallest tank whose moment is within `tolerance` of the unbounded value, with the
    /// estimate's own uncertainty added to its difference.
    pub fn smallest_within(&self, tolerance: Real) -> Option<&TankRun> {
        let u = (self.unbounded.uncertainty / self.unbounded.value).abs();
        self.runs
            .iter()
            .zip(&self.rel_error)
            .find(|(_, e)| **e + u <= tolerance)
            .map(|(r, _)| r)
    }

    /// The report as a markdown section.
    pub fn to_markdown(&self) -> String {
        let mut md = format!(
            "### {}\n\nCell {} m, CFL {}. The mean moment ({}) in each tank, its difference \
             from the unbounded tank's, the cells and the wall time.\n\n| margin (m) | tank (m) \
             | cells | mean moment | from unbounded | wall (s) |\n|---|---|---|---|---|---|\n",
            self.scene, self.spacing, self.cfl, self.unit
        );
        for (r, e) in self.runs.iter().zip(&self.rel_error) {
            md += &format!(
                "| {} | {:.2} x {:.2} x {:.2} | {} | {:.4} | {:.1}% | {:.1} |\n",
                r.margin,
                r.tank[0],
                r.tank[1],
                r.tank[2],
                r.cells,
                r.moment,
                100.0 * e,
                r.wall_time_s
            );
        }
        let u = &self.unbounded;
        md += &format!(
            "\nUnbounded tank: **{:.4} +- {:.4} {}** ({:.1}%), {} over the three largest tanks \
             in the inverse of the tank's smallest extent{}.\n",
            u.value,
            u.uncertainty,
            self.unit,
            100.0 * (u.uncertainty / u.value).abs(),
            if u.monotone {
                "Richardson extrapolation (order held to 1-2)"
            } else {
                "their mean with 1.25 times their range (not monotone)"
            },
            u.observed_order
                .map_or(String::new(), |p| format!(", observed order {p:.2}"))
        );
        md
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(margin: Real, size: Real, moment: Real) -> TankRun {
        TankRun {
            margin,
            tank: [size, size + 0.1, size],
            cells: 1,
            moment,
            wall_time_s: 1.0,
        }
    }

    /// A moment confined as `M(L) = M_inf + c / L^2`, on tanks a constant ratio apart,
    /// extrapolates to `M_inf` exactly; each tank's error is its confinement's share, and the
    /// smallest tank within a tolerance is the first whose share, plus the estimate's
    /// uncertainty (1.25 times the largest tank's distance), is below it.
    #[test]
    fn a_second_order_confinement_extrapolates_to_the_unbounded_value() {
        let (m_inf, c) = (-0.2, 0.004);
        let sizes = [0.4, 0.512, 0.64, 0.8, 1.0];
        let runs: Vec<TankRun> = sizes
            .iter()
            .enumerate()
            .rev()
            .map(|(k, &l)| run(0.1 * k as Real, l, m_inf + c / (l * l)))
            .collect();
        let report = TankReport::new("s", "mN m", 0.01, 0.5, runs).expect("report");
        assert_eq!(report.runs[0].margin, 0.0, "sorted smallest first");
        assert!((report.unbounded.value - m_inf).abs() < 1e-12, "{report:?}");
        for (r, e) in report.runs.iter().zip(&report.rel_error) {
            let size = r.tank[0];
            let want = (c / (size * size) / m_inf).abs();
            assert!((e - want).abs() < 1e-9, "{size}: {e} vs {want}");
        }
        // Errors 12.5%, 7.6%, 4.9%, 3.1%, 2%; the estimate's uncertainty 1.25 x 2% = 2.5%.
        let within = report.smallest_within(0.06).expect("one within 6%");
        assert_eq!(within.tank[0], 0.8);
        assert!(report.smallest_within(0.02).is_none());
        assert!(TankReport::new("s", "mN m", 0.01, 0.5, vec![run(0.0, 0.5, 1.0)]).is_none());
    }

    /// Growing the tank moves the object and the palm with its centre: their distances to each
    /// other and to the tank's centre do not change.
    #[test]
    fn a_margin_grows_the_tank_around_the_scene() {
        let json = include_str!("../../examples/scenes/cube_pinch_3d.json");
        let spec = crate::scene::parse_spec3d(json).expect("parses");
        let grown = with_margin(&spec, 0.1);
        assert!((grown.tank.width - spec.tank.width - 0.2).abs() < 1e-12);
        let (o, g) = (
            spec.object.as_ref().unwrap(),
            grown.object.as_ref().unwrap(),
        );
        let (p, q) = (
            &spec.hand.as_ref().unwrap().palm,
            &grown.hand.as_ref().unwrap().palm,
        );
        for k in 0..3 {
            assert!(((g.center[k] - q.position[k]) - (o.center[k] - p.position[k])).abs() < 1e-12);
        }
        assert!(
            (g.center[0] - 0.5 * grown.tank.width - (o.center[0] - 0.5 * spec.tank.width)).abs()
                < 1e-12
        );
        crate::scene::Scene3d::check(&grown).expect("the grown scene checks");
    }
}
