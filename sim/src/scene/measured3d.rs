//! How far a 3D grid run is from converged, as the committed two-way study measured it (issue
//! 34 item 5), and the 3D presets chosen from it.
//!
//! The study is `preshape study convergence` on the two built-in hands over the cube, the pinch
//! (`examples/scenes/cube_pinch_3d.json`) and the five-finger hand's cylindrical preshape
//! (`cube_five_finger_3d.json`): cells of 10, 7.5, 6, 5 and 4 mm, each at CFL 0.5, 0.25 and
//! 0.125, and at CFL 0.5 with the hand moved by 1/4, 1/2 and 3/4 of a cell along the diagonal
//! (each less its share of a whole cell's move), the mean moment's largest component (M_z)
//! extrapolated to `dt -> 0` per cell and to `h -> 0` over the three finest cells
//! (`convergence.rs`). A run's error is the worst over its cell's placements against that
//! estimate, and the worse of the two scenes (since 0.4.9; the pinch's alone before).

use crate::result::PresetError;
use crate::scene::Preset;
use crate::units::Real;

/// Where the study is committed.
pub const GRID_3D_STUDY: &str = "docs/accuracy/convergence3d/convergence.md";
/// The CFL number of the study's runs with placements (the 3D default).
pub const GRID_3D_MEASURED_CFL: Real = 0.5;
/// The relative uncertainty of the study's estimates of the converged mean moment, the larger
/// of the two scenes': the pinch's (-0.2106 mN m +- 13.3%), whose three finest cells' values do
/// not converge monotonically (-0.2204, -0.2122, -0.1994 mN m at 6, 5 and 4 mm, placements
/// averaged), so the estimate is their mean with 1.25 times their range. The five-finger
/// hand's converge (-0.9324, -0.9165, -0.9131 mN m): -0.9034 mN m +- 1.4% (Richardson at
/// second order). Finer cells (3 mm is 8 M cells) exceed [`crate::scene`]'s 4 M-cell limit on
/// this machine.
pub const GRID_3D_REFERENCE_UNCERTAINTY: Real = 0.1327;
/// Per cell (m): the mean moment's and the last step's moment's relative errors at
/// [`GRID_3D_MEASURED_CFL`], the worst over the scenes as given and their three placements (the
/// pinch's but at 5 mm, where the five-finger hand's placements give 10.3% against the pinch's
/// 5.6%). The last step's moment is the one a run lands on at contact, which the cell moves a
/// lot.
const GRID_3D_MEASURED_CELLS: [(Real, Real, Real); 5] = [
    (0.01, 0.1985, 0.9960),
    (0.0075, 0.1995, 0.6440),
    (0.006, 0.1142, 0.5536),
    (0.005, 0.1032, 0.2400),
    (0.004, 0.0509, 0.1993),
];
/// The presets' cells: `fast` 1 cm (19.9%; 5.5 s for the pinch and 4.7 s for the five-finger
/// hand on 2 cores), `standard` 5 mm (10.3%; 32 s and 36 s), `accurate` 4 mm (5.1%; 61 s and
/// 84 s).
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
        measured_against: "the Richardson estimate of the converged mean moment's largest \
                           component in space, time and placement (cells 6, 5 and 4 mm, each at \
                           CFL 0.5, 0.25 and 0.125 and with the hand moved by 1/4, 1/2 and 3/4 \
                           of a cell), the worse of two scenes (the pinch and the five-finger \
                           hand over the cube); moment_z_rel_error is the last step's moment's"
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
