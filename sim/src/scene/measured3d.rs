//! How far a 3D grid run is from converged, as the committed two-way study measured it (issue
//! 34 item 5), and the 3D presets chosen from it.
//!
//! The study is `preshape study convergence` on the two built-in hands over the cube, the pinch
//! (`examples/scenes/cube_pinch_3d.json`) and the five-finger hand's cylindrical preshape
//! (`cube_five_finger_3d.json`): cells of 10, 7.5, 6, 5, 4, 3.5 and 3 mm, each at CFL 0.5, 0.25
//! and 0.125, and at CFL 0.5 on grids shifted under the unchanged scene by 1/4, 1/2 and 3/4 of
//! a cell along the diagonal (since 0.4.14; until then the hand was moved instead, each
//! placement less its share of a whole cell's move, which left the object's alignment with
//! the cells fixed at each cell size), the mean moment's largest component (M_z) extrapolated
//! to `dt -> 0` per cell, averaged over the placements and extrapolated to `h -> 0` over the
//! three finest cells (`convergence.rs`). A run's error is the worst over its cell's
//! placements against that estimate, and the worse of the two scenes.

use crate::result::PresetError;
use crate::scene::Preset;
use crate::units::Real;

/// Where the study is committed.
pub const GRID_3D_STUDY: &str = "docs/accuracy/convergence3d/convergence.md";
/// The CFL number of the study's runs with placements (the 3D default).
pub const GRID_3D_MEASURED_CFL: Real = 0.5;
/// The relative uncertainty of the study's estimates of the converged mean moment, the larger
/// of the two scenes': the five-finger hand's (-0.6923 mN m +- 33.5%). Averaged over the grid's
/// placements both scenes' moments fall steadily from 5 to 3 mm (the pinch -0.2136, -0.2036,
/// -0.1976, -0.1919; the five fingers -0.9419, -0.9194, -0.9035, -0.8738 mN m), so each
/// estimate is a first-order extrapolation (the pinch's at its observed order 0.97, -0.1589
/// +- 29.3%; the five fingers' steps do not shrink, so at order 1). The fingers' effective
/// thickness is the cause: at 5 mm 1.6 cm fingers give the pinch 0.728 of 2 cm fingers' moment,
/// so the cell's slope is that of a thickness 0.71 cells too large (docs/3d.md, "Where the
/// scene falls on the grid"). (0.4.13, with the hand moved: 10.3%, around a mean of the three
/// finest cells that the drift left behind.)
pub const GRID_3D_REFERENCE_UNCERTAINTY: Real = 0.3352;
/// Per cell (m): the mean moment's and the last step's moment's relative errors at
/// [`GRID_3D_MEASURED_CFL`], the worst over the scenes and their four grid placements. The
/// last step's moment is the one a run lands on at contact, which the cell moves a lot.
const GRID_3D_MEASURED_CELLS: [(Real, Real, Real); 7] = [
    (0.01, 0.5890, 1.0625),
    (0.0075, 0.5903, 0.7990),
    (0.006, 0.4768, 0.5984),
    (0.005, 0.5065, 0.6230),
    (0.004, 0.3799, 0.4992),
    (0.0035, 0.4066, 0.4369),
    (0.003, 0.3003, 0.3505),
];
/// The presets' cells: `fast` 1 cm (58.9%; 5.5 s for the pinch and 4.7 s for the five-finger
/// hand on 2 cores), `standard` 5 mm (50.6%; 32 s and 36 s), `accurate` 4 mm (38.0%; 61 s and
/// 84 s). 3 mm is closer (30.0%) at three to four times 4 mm's cost (3-4 min a run); the
/// presets stay where they were until the fingers' thickness is corrected (docs/3d.md).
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
                           space, time and placement (cells 4, 3.5 and 3 mm, each at CFL 0.5, \
                           0.25 and 0.125 and on grids shifted under the scene by 1/4, 1/2 and \
                           3/4 of a cell; a first-order extrapolation, 1.25 times its distance \
                           as its uncertainty), the worse of two scenes (the pinch and the \
                           five-finger hand over the cube), each run's the worst of its cell's \
                           four grid placements; moment_z_rel_error is the last step's moment's"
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
