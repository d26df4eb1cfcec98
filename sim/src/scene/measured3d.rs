//! How far a 3D grid run is from converged, as the committed two-way study measured it (issue
//! 34 item 5), and the 3D presets chosen from it.
//!
//! The study is `preshape study convergence` on the two built-in hands over the cube, the pinch
//! (`examples/scenes/cube_pinch_3d.json`) and the five-finger hand's cylindrical preshape
//! (`cube_five_finger_3d.json`): cells of 10, 7.5, 6, 5, 4, 3.5 and 3 mm (since 0.4.13; 10-4 mm
//! before), each at CFL 0.5, 0.25 and 0.125, and at CFL 0.5 with the hand moved by 1/4, 1/2
//! and 3/4 of a cell along the diagonal (each less its share of a whole cell's move), the mean
//! moment's largest component (M_z) extrapolated to `dt -> 0` per cell and to `h -> 0` over the
//! three finest cells (`convergence.rs`). A run's error is the worst over its cell's placements
//! against that estimate, and the worse of the two scenes (since 0.4.9; the pinch's alone
//! before).

use crate::result::PresetError;
use crate::scene::Preset;
use crate::units::Real;

/// Where the study is committed.
pub const GRID_3D_STUDY: &str = "docs/accuracy/convergence3d/convergence.md";
/// The CFL number of the study's runs with placements (the 3D default).
pub const GRID_3D_MEASURED_CFL: Real = 0.5;
/// The relative uncertainty of the study's estimates of the converged mean moment, the larger
/// of the two scenes': the pinch's (-0.1942 mN m +- 10.3%). Neither scene's three finest cells
/// (4, 3.5 and 3 mm, placements averaged) converge monotonically (the pinch -0.2016, -0.1973,
/// -0.1887; the five fingers -0.9131, -0.8969, -0.8603 mN m), so each estimate is their mean
/// with 1.25 times their range: the five fingers' -0.8830 mN m +- 7.9%. (Until 0.4.12, from
/// 6-4 mm: 13.3%, the pinch's, and the five fingers' 1.4%, which the 3 mm cell contradicts.)
pub const GRID_3D_REFERENCE_UNCERTAINTY: Real = 0.1033;
/// Per cell (m): the mean moment's and the last step's moment's relative errors at
/// [`GRID_3D_MEASURED_CFL`], the worst over the scenes as given and their three placements
/// (the pinch's at every cell but 4 and 3.5 mm, where the five-finger hand's is worse). The
/// last step's moment is the one a run lands on at contact, which the cell moves a lot.
const GRID_3D_MEASURED_CELLS: [(Real, Real, Real); 7] = [
    (0.01, 0.3002, 0.8029),
    (0.0075, 0.3013, 0.4850),
    (0.006, 0.2088, 0.4033),
    (0.005, 0.1454, 0.1200),
    (0.004, 0.0590, 0.0833),
    (0.0035, 0.0805, 0.0635),
    (0.003, 0.0848, 0.1113),
];
/// The presets' cells: `fast` 1 cm (30.0%; 5.5 s for the pinch and 4.7 s for the five-finger
/// hand on 2 cores), `standard` 5 mm (14.5%; 32 s and 36 s), `accurate` 4 mm (5.9%; 61 s and
/// 84 s). The finer cells the study ran are no closer to its estimates (8.1% at 3.5 mm, 8.5%
/// at 3 mm, 1.5-2 min and 3-4 min a run) and cost two to four times 4 mm's.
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
                           0.25 and 0.125 and with the hand moved by 1/4, 1/2 and 3/4 of a \
                           cell; not monotone, so their mean with 1.25 times their range as its \
                           uncertainty), the worse of two scenes (the pinch and the five-finger \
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
