//! The grid-placement study of a 3D scene: the same scene (the object and the hand where they
//! are) run on grids shifted under it by shares of a cell along the diagonal, at every cell of
//! a ladder. The grid centres a cell on the object's centre, so without a shift a scene falls
//! on the cells in one way per cell size, and that way changes from one cell size to the next
//! (the cube's faces, a fixed distance from its centre, sit at a different share of a cell at
//! each size). What the moment does under the shift is discretisation error that a ladder of
//! unshifted runs samples once per cell: if its spread is comparable with the steps between
//! cells, the ladder's steps are that sampling, not convergence. The placements' mean at each
//! cell is then the quantity to extrapolate ([`crate::convergence::extrapolate`]), and its
//! standard error part of the estimate's uncertainty.

use crate::convergence::{extrapolate, Alignment, Extrapolation};
use crate::units::Real;
use serde::Serialize;

/// One run: a cell, a shift and the mean moment's studied component.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlacementRun {
    pub spacing: Real,
    /// The grid's shift, a share of a cell along (1, 1, 1).
    pub shift: Real,
    pub cells: u64,
    pub steps: u64,
    /// The mean moment's studied component over the approach (the report's unit).
    pub moment: Real,
    /// The same from the cross-check (the surface integral of pressure and viscous traction),
    /// where the run kept it.
    pub surface_moment: Option<Real>,
    /// The same component at the run's end.
    pub moment_end: Real,
    pub sim_time_s: Real,
    pub wall_time_s: Real,
}

/// One cell's runs over the shifts.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlacementCell {
    pub spacing: Real,
    /// The mean moment over the shifts (`unmoved` is the unshifted run's).
    pub mean: Alignment,
    /// The end moment over the shifts.
    pub end: Alignment,
    /// The cross-check's mean moment over the shifts, where every run at the cell kept it.
    pub surface: Option<Alignment>,
}

/// The study of one scene at one CFL number.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlacementReport {
    pub scene: String,
    pub unit: String,
    pub cfl: Real,
    /// Coarsest cell first, each cell's shifts in the order run.
    pub runs: Vec<PlacementRun>,
    /// Coarsest cell first.
    pub cells: Vec<PlacementCell>,
    /// The three finest cells' unshifted values, extrapolated.
    pub unshifted_estimate: Option<Extrapolation>,
    /// The three finest cells' placement means, extrapolated; the finest cell's standard error
    /// over its shifts is added to the uncertainty.
    pub placed_estimate: Option<Extrapolation>,
}

impl PlacementReport {
    /// Groups `runs` by cell (coarsest first); each cell needs its unshifted run (shift 0).
    /// The estimates need three cells.
    pub fn new(scene: &str, unit: &str, cfl: Real, mut runs: Vec<PlacementRun>) -> Self {
        runs.sort_by(|a, b| {
            b.spacing
                .total_cmp(&a.spacing)
                .then(a.shift.total_cmp(&b.shift))
        });
        let mut spacings: Vec<Real> = runs.iter().map(|r| r.spacing).collect();
        spacings.dedup();
        let cells: Vec<PlacementCell> = spacings
            .iter()
            .filter_map(|&h| {
                let at: Vec<&PlacementRun> = runs.iter().filter(|r| r.spacing == h).collect();
                let unshifted = at.iter().find(|r| r.shift == 0.0)?;
                let means: Vec<Real> = at.iter().map(|r| r.moment).collect();
                let ends: Vec<Real> = at.iter().map(|r| r.moment_end).collect();
                let surfaces: Option<Vec<Real>> = at.iter().map(|r| r.surface_moment).collect();
                Some(PlacementCell {
                    spacing: h,
                    mean: Alignment::of(unshifted.moment, &means),
                    end: Alignment::of(unshifted.moment_end, &ends),
                    surface: surfaces
                        .zip(unshifted.surface_moment)
                        .map(|(v, u)| Alignment::of(u, &v)),
                })
            })
            .collect();
        let finest = |value: &dyn Fn(&PlacementCell) -> Real| {
            let n = cells.len();
            (n >= 3).then(|| {
                let c = &cells[n - 3..];
                extrapolate(
                    [c[0].spacing, c[1].spacing, c[2].spacing],
                    [value(&c[0]), value(&c[1]), value(&c[2])],
                )
            })
        };
        let unshifted_estimate = finest(&|c| c.mean.unmoved);
        let placed_estimate = finest(&|c| c.mean.mean).map(|mut e| {
            e.uncertainty += cells.last().map_or(0.0, |c| c.mean.standard_error);
            e
        });
        PlacementReport {
            scene: scene.into(),
            unit: unit.into(),
            cfl,
            runs,
            cells,
            unshifted_estimate,
            placed_estimate,
        }
    }

    /// The report as a markdown section.
    pub fn to_markdown(&self) -> String {
        let mut shifts: Vec<Real> = self.runs.iter().map(|r| r.shift).collect();
        shifts.sort_by(|a, b| a.total_cmp(b));
        shifts.dedup();
        let mut md = format!(
            "### {}\n\nCFL {}. The mean moment ({}) over the approach on grids shifted under \
             the scene by a share of a cell along the diagonal; then the shifts' mean, half \
             their range and the mean's standard error; the step from the next coarser cell's \
             unshifted run and mean.\n\n| cell (m) |",
            self.scene, self.cfl, self.unit
        );
        for s in &shifts {
            md += &format!(" shift {s} |");
        }
        md += " mean | half range | standard error | step unshifted | step of the mean | \
               cross-check's half range |\n|---|";
        md += &"---|".repeat(shifts.len() + 6);
        md += "\n";
        let mut previous: Option<&PlacementCell> = None;
        for c in &self.cells {
            md += &format!("| {} |", c.spacing);
            for s in &shifts {
                match self
                    .runs
                    .iter()
                    .find(|r| r.spacing == c.spacing && r.shift == *s)
                {
                    Some(r) => md += &format!(" {:.4} |", r.moment),
                    None => md += " |",
                }
            }
            let m = &c.mean;
            let step = |now: Real, before: Option<Real>| {
                before.map_or("".to_string(), |b| {
                    format!("{:+.1}%", 100.0 * (now - b) / b.abs().max(1e-300))
                })
            };
            md += &format!(
                " {:.4} | {:.1}% | {:.1}% | {} | {} | {} |\n",
                m.mean,
                100.0 * m.relative_spread(),
                100.0 * m.standard_error / m.mean.abs().max(1e-300),
                step(m.unmoved, previous.map(|p| p.mean.unmoved)),
                step(m.mean, previous.map(|p| p.mean.mean)),
                c.surface.map_or("not kept".to_string(), |s| format!(
                    "{:.1}%",
                    100.0 * s.relative_spread()
                )),
            );
            previous = Some(c);
        }
        for (what, e) in [
            ("unshifted runs", &self.unshifted_estimate),
            ("placement means", &self.placed_estimate),
        ] {
            if let Some(e) = e {
                md += &format!(
                    "\nThe three finest cells' {what}: {:.4} +- {:.4} {} ({:.1}%), {}.\n",
                    e.value,
                    e.uncertainty,
                    self.unit,
                    100.0 * (e.uncertainty / e.value).abs(),
                    match e.observed_order {
                        Some(p) => format!("Richardson extrapolation, observed order {p:.2}"),
                        None => "not monotone: their mean, 1.25 x their range".to_string(),
                    }
                );
            }
        }
        md
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(spacing: Real, shift: Real, moment: Real) -> PlacementRun {
        PlacementRun {
            spacing,
            shift,
            cells: 1,
            steps: 1,
            moment,
            surface_moment: None,
            moment_end: moment,
            sim_time_s: 0.25,
            wall_time_s: 1.0,
        }
    }

    /// A moment that converges at second order but carries a placement error that changes
    /// sign from one cell to the next: the unshifted runs zigzag, the shifts' means converge,
    /// and their extrapolation finds the limit the unshifted runs cannot.
    #[test]
    fn the_shifts_mean_takes_out_an_error_the_unshifted_ladder_samples_once_per_cell() {
        let limit = -1.0;
        let physics = |h: Real| limit * (1.0 + 400.0 * h * h);
        // Zero-mean over the four shifts, a different phase at each cell.
        let placement =
            |h: Real, s: Real| 0.05 * (2.0 * std::f64::consts::PI * (s + h / 0.0013)).sin();
        let mut runs = Vec::new();
        for h in [0.008, 0.004, 0.002, 0.001] {
            for s in [0.0, 0.25, 0.5, 0.75] {
                runs.push(run(h, s, physics(h) * (1.0 + placement(h, s))));
            }
        }
        let r = PlacementReport::new("test", "mN m", 0.5, runs);
        assert_eq!(r.cells.len(), 4);
        assert_eq!(r.cells[0].spacing, 0.008, "coarsest first");
        for c in &r.cells {
            assert!((c.mean.mean - physics(c.spacing)).abs() < 1e-12, "{c:?}");
            assert_eq!(c.mean.runs, 4);
        }
        let placed = r.placed_estimate.unwrap();
        assert!(placed.monotone);
        assert!((placed.value - limit).abs() < 1e-9, "{placed:?}");
        let unshifted = r.unshifted_estimate.unwrap();
        assert!((unshifted.value - limit).abs() > 0.03, "{unshifted:?}");
        let md = r.to_markdown();
        assert!(
            md.contains("| 0.001 |") && md.contains("shift 0.75"),
            "{md}"
        );
    }

    /// A cell without its unshifted run is left out rather than guessed.
    #[test]
    fn a_cell_needs_its_unshifted_run() {
        let runs = vec![run(0.005, 0.0, -1.0), run(0.004, 0.5, -1.0)];
        let r = PlacementReport::new("test", "mN m", 0.5, runs);
        assert_eq!(r.cells.len(), 1);
        assert!(r.placed_estimate.is_none());
    }
}
