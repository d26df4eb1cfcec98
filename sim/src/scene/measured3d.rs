//! How far a 3D grid run is from converged, as the committed two-way study measured it (issue
//! 34 item 5), and the 3D presets chosen from it.
//!
//! The study is `preshape study convergence` on the two built-in hands over the cube, the pinch
//! (`examples/scenes/cube_pinch_3d.json`) and the five-finger hand's cylindrical preshape
//! (`cube_five_finger_3d.json`): cells of 10, 7.5, 6, 5 and 4 mm, each at CFL 0.5, 0.25 and
//! 0.125, and at CFL 0.5 on grids shifted under the unchanged scene by 1/4, 1/2 and 3/4 of a
//! cell along the diagonal, the mean moment's largest component (M_z) extrapolated to `dt -> 0`
//! per cell, averaged over the placements and extrapolated to `h -> 0` over the three finest
//! cells (`convergence.rs`). A run's error is the worst over its cell's placements against that
//! estimate, and the worse of the two scenes. Since 0.4.15 the runs are the first-order blend's
//! (`grid::IMMERSION_3D`); the zeroth order's study (to 3 mm) is kept in
//! `docs/accuracy/convergence3d/zeroth_order_0.4.14/`.

use crate::result::PresetError;
use crate::scene::Preset;
use crate::units::Real;

/// Where the study is committed.
pub const GRID_3D_STUDY: &str = "docs/accuracy/convergence3d/convergence.md";
/// The CFL number of the study's runs with placements (the 3D default).
pub const GRID_3D_MEASURED_CFL: Real = 0.5;
/// The relative uncertainty of the study's estimates of the converged mean moment, the larger
/// of the two scenes': the pinch's (-0.1509 mN m +- 23.6%; the five fingers -0.7326 +- 20.5%).
/// Averaged over the grid's placements both moments fall from 6 to 4 mm with steps that grow
/// (the pinch -0.1854, -0.1831, -0.1772; the five fingers -0.8745, -0.8713, -0.8455 mN m,
/// time-converged), so each estimate is a first-order extrapolation. The zeroth-order blend's
/// estimates from 5-3 mm (-0.1589 and -0.6923) and the retraction experiment's (-0.158 and
/// -0.719) lie within both bars (docs/3d.md, "The first-order blend"). (0.4.14, zeroth order:
/// 33.5%.)
pub const GRID_3D_REFERENCE_UNCERTAINTY: Real = 0.2357;
/// Per cell (m): the mean moment's and the last step's moment's relative errors at
/// [`GRID_3D_MEASURED_CFL`], the worst over the scenes and their four grid placements. The
/// last step's moment is the one a run lands on at contact, which the cell moves a lot.
/// (0.4.14, zeroth order: 58.9%, 59.0%, 47.7%, 50.6% and 38.0% from 1 cm to 4 mm.)
const GRID_3D_MEASURED_CELLS: [(Real, Real, Real); 5] = [
    (0.01, 0.3720, 1.0238),
    (0.0075, 0.3524, 0.5254),
    (0.006, 0.2900, 0.5360),
    (0.005, 0.3164, 0.4541),
    (0.004, 0.2308, 0.3281),
];
/// The presets' cells: `fast` 1 cm (37.2%; about 7 s for either example on 2 cores), `standard`
/// 5 mm (31.6%; 34 s and 52 s), `accurate` 4 mm (23.1%; 66 s and 100-250 s). The first-order
/// study stops at 4 mm; the zeroth order's reached 3 mm (30.0% there), at three to four times
/// 4 mm's cost.
const GRID_3D_FAST: Real = 0.01;
const GRID_3D_STANDARD: Real = 0.005;
const GRID_3D_ACCURATE: Real = 0.004;

/// The measured error of a 3D grid run at `spacing` and `cfl`, when the study ran that cell at
/// that CFL with its placements; `None` for any other resolution (the study says nothing
/// about it).
pub fn grid_3d_measured_error(spacing: Real, cfl: Real) -> Option<PresetError> {
    let same = |a: Real, b: Real| (a - b).abs() <= 1e-9 * b.abs();
    if !same(cfl, GRID_3D_MEASURED_CFL) {
        return None;
    }
    let &(_, mean, end) = GRID_3D_MEASURED_CELLS.iter().find(|c| same(spacing, c.0))?;
    Some(PresetError {
        mean_moment_rel_error: mean,
        moment_z_rel_error: end,
        source: GRID_3D_STUDY.into(),
        measured_against: "the estimate of the converged mean moment's largest component in \
                           space, time and placement (cells 6, 5 and 4 mm, each at CFL 0.5, \
                           0.25 and 0.125 and on grids shifted under the scene by 1/4, 1/2 and \
                           3/4 of a cell, the first-order blend; a first-order extrapolation, \
                           1.25 times its distance as its uncertainty), the worse of two scenes \
                           (the pinch and the five-finger hand over the cube), each run's the \
                           worst of its cell's four grid placements; moment_z_rel_error is the \
                           last step's moment's"
            .into(),
        reference_uncertainty: Some(GRID_3D_REFERENCE_UNCERTAINTY),
    })
}

/// The cells (m) the study measured, coarsest first.
pub fn grid_3d_measured_cells() -> impl Iterator<Item = Real> {
    GRID_3D_MEASURED_CELLS.iter().map(|c| c.0)
}

/// A 3D preset's cell (m), at [`GRID_3D_MEASURED_CFL`]: each one the study measured.
pub fn preset_spacing_3d(preset: Preset) -> Real {
    match preset {
        Preset::Fast => GRID_3D_FAST,
        Preset::Standard => GRID_3D_STANDARD,
        Preset::Accurate => GRID_3D_ACCURATE,
    }
}
