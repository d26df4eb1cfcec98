//! The 3D sampling design (issue 34 item 6): the same Latin hypercube as in 2D, mapped to a
//! cube held in the tank and a built-in hand above it, for the thesis's two questions in 3D
//! (section 5.1, figures 5.7-5.8): *preshape* (every finger's two joint angles, the palm's
//! pose given) and *approach* (a preshape family given, the palm's pose and aperture).
//!
//! Every sample's scene is a complete 3D scene file with explicit fingers, so it reruns alone.

use super::design::{Design, MapKind, DIMS};
use serde::{Deserialize, Serialize};
use sim::hand3d::builtin_fingers;
use sim::scene::measured3d::{preset_spacing_3d, GRID_3D_MEASURED_CFL};
use sim::scene::spec3d::{
    BuiltinHand, Finger3dSpec, Fluid3dSpec, Hand3dSpec, Numerics3dSpec, Object3dSpec, Palm3dSpec,
    Shape3dKind, Tank3dSpec,
};
use sim::scene::{Scene3d, Scene3dSpec};
use sim::units::{rotation_rpy, Real, Vec3};

/// The ranges of a 3D design, all uniform (degrees and metres). The cube sits in the default
/// 0.6 m tank, whose walls move the examples' moment by 0.1-0.7% (docs/3d.md); the hand
/// approaches it from above, its palm turned about the approach and the approach tilted
/// from the vertical.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Ranges3d {
    /// The built-in hand whose fingers are sampled.
    pub hand: BuiltinHand,
    /// The cube's edge (m).
    pub cube_edge: [Real; 2],
    /// The cube's centre (m), fixed: the palm is placed relative to it. Low in the tank, so
    /// that the largest cube with the hand retreated to clear it fits below the lid.
    pub cube_center: [Real; 3],
    /// The cube's turn about the vertical (its pitch, degrees).
    pub cube_turn_deg: [Real; 2],
    /// The cube's tilts about x and z (its roll and yaw, degrees).
    pub cube_tilt_deg: [Real; 2],
    /// The palm's turn about the approach direction (its roll, degrees).
    pub palm_roll_deg: [Real; 2],
    /// The approach's tilts from straight down, in the x-y plane (the yaw less -90) and in the
    /// y-z plane (the pitch), degrees.
    pub approach_tilt_deg: [Real; 2],
    /// Offsets of the palm's axis from the cube's centre across the palm (thumb to fingers)
    /// and along the row of fingers (m).
    pub offset_across: [Real; 2],
    pub offset_along: [Real; 2],
    /// How far the fingertips' mean reach along the approach ends past the cube's support
    /// towards the hand (m).
    pub tip_depth: [Real; 2],
    /// Preshape map: every finger's proximal angle, opening it outwards (degrees).
    pub proximal_deg: [Real; 2],
    /// Preshape map: every finger's distal bend back towards the palm's middle (degrees).
    pub distal_deg: [Real; 2],
    /// Approach map: the preshape families, each one distal bend for every finger (degrees).
    pub distal_bends_deg: Vec<Real>,
    /// Approach map: the aperture less the cube's width across the palm (m).
    pub aperture_margin: [Real; 2],
    /// Simulated time limit per sample (s).
    pub duration_s: Real,
    /// A sample touching sooner than this is not usable (s), as in 2D.
    pub min_contact_time_s: Real,
    /// The palm moves back along the approach in steps of this size (m) until the hand starts
    /// this far beyond the contact gap and reaches it no sooner than 1.2 `min_contact_time_s`.
    pub start_clearance_m: Real,
}

impl Default for Ranges3d {
    fn default() -> Self {
        Ranges3d {
            hand: BuiltinHand::FiveFinger,
            cube_edge: [0.16, 0.24],
            cube_center: [0.3, 0.2, 0.3],
            cube_turn_deg: [-20.0, 20.0],
            cube_tilt_deg: [-8.0, 8.0],
            palm_roll_deg: [-20.0, 20.0],
            approach_tilt_deg: [-10.0, 10.0],
            offset_across: [-0.03, 0.03],
            offset_along: [-0.03, 0.03],
            tip_depth: [-0.01, 0.04],
            proximal_deg: [40.0, 70.0],
            distal_deg: [35.0, 70.0],
            distal_bends_deg: vec![35.0, 45.0, 55.0, 65.0],
            aperture_margin: [0.02, 0.08],
            duration_s: 1.0,
            min_contact_time_s: 0.1,
            start_clearance_m: 0.005,
        }
    }
}

/// The design dimensions the 3D scene reads: 10 for the cube and the palm, then the map's own
/// (two per finger for `preshape`, the margin and the family for `approach`).
const POSE_DIMS: usize = 10;

impl Design {
    /// The 3D scene of a design point, or why it has none.
    pub fn scene_3d(&self, r: &Ranges3d, u: &[Real; DIMS]) -> Result<Scene3dSpec, String> {
        let lerp = |range: [Real; 2], t: Real| range[0] + (range[1] - range[0]) * t;
        let edge = lerp(r.cube_edge, u[0]);
        let cube_deg = [
            lerp(r.cube_tilt_deg, u[1]),
            lerp(r.cube_turn_deg, u[2]),
            lerp(r.cube_tilt_deg, u[3]),
        ];
        let palm_deg = [
            lerp(r.palm_roll_deg, u[4]),
            lerp(r.approach_tilt_deg, u[5]),
            -90.0 + lerp(r.approach_tilt_deg, u[6]),
        ];
        let mut fingers = builtin_fingers(r.hand);
        let need = POSE_DIMS + 2 * fingers.len();
        if self.map == MapKind::Preshape && need > DIMS {
            return Err(format!(
                "{} fingers need {need} design dimensions, more than {DIMS}",
                fingers.len()
            ));
        }
        let rotation = rotation_rpy(palm_deg.map(Real::to_radians));
        let (along_approach, across, along_row) =
            (rotation.x_axis, rotation.y_axis, rotation.z_axis);
        let center = Vec3::from(r.cube_center);
        let cube_rotation = rotation_rpy(cube_deg.map(Real::to_radians));
        let corners = corners(edge, center, cube_rotation);
        let support = corners
            .iter()
            .map(|p| (*p - center).dot(-along_approach))
            .fold(0.0, Real::max);
        match self.map {
            MapKind::Preshape => {
                for (k, f) in fingers.iter_mut().enumerate() {
                    let s = f.base[1].signum();
                    let a = lerp(r.proximal_deg, u[POSE_DIMS + 2 * k]);
                    let b = lerp(r.distal_deg, u[POSE_DIMS + 2 * k + 1]);
                    f.joints_deg = [s * a, -s * b];
                }
            }
            MapKind::Approach => {
                let n = r.distal_bends_deg.len();
                let family = ((u[POSE_DIMS + 1] * n as Real) as usize).min(n - 1);
                let b = r.distal_bends_deg[family];
                let width = corners
                    .iter()
                    .map(|p| (*p - center).dot(across).abs())
                    .fold(0.0, Real::max);
                let aperture = 2.0 * width + lerp(r.aperture_margin, u[POSE_DIMS]);
                let a =
                    proximal_for_aperture(&fingers, palm_deg, b, aperture).ok_or_else(|| {
                        format!(
                            "aperture {aperture:.3} m is out of reach with distal bend {b:.1} deg"
                        )
                    })?;
                fingers = symmetric_preshape(&fingers, a, b);
            }
        }
        let reach = mean_tip_reach(&fingers, palm_deg)?;
        let wrist = center - along_approach * (support + reach - lerp(r.tip_depth, u[9]))
            + across * lerp(r.offset_across, u[7])
            + along_row * lerp(r.offset_along, u[8]);
        let object = Object3dSpec {
            shape: Shape3dKind::Box,
            size: Some([edge; 3]),
            center: r.cube_center,
            orientation_deg: cube_deg,
            ..Object3dSpec::default()
        };
        let palm = Palm3dSpec {
            position: wrist.to_array(),
            orientation_deg: palm_deg,
            ..Palm3dSpec::default()
        };
        let mut spec = scene_of(
            object,
            palm,
            fingers,
            preset_spacing_3d(self.preset),
            r.duration_s,
        );
        place_clear_of_contact(
            &mut spec,
            along_approach,
            r.start_clearance_m,
            1.2 * r.min_contact_time_s,
        );
        Ok(spec)
    }
}

/// The 3D scene a design point or a 3D answer runs: the default tank, `object` held, the hand
/// of `fingers` at `palm`, on the grid at `spacing` and the 3D study's CFL number.
pub fn scene_of(
    object: Object3dSpec,
    palm: Palm3dSpec,
    fingers: Vec<Finger3dSpec>,
    spacing: Real,
    duration_s: Real,
) -> Scene3dSpec {
    Scene3dSpec {
        dimension: 3,
        tank: Tank3dSpec::default(),
        fluid: Fluid3dSpec {
            spacing,
            ..Fluid3dSpec::default()
        },
        object: Some(object),
        hand: Some(Hand3dSpec {
            builtin: None,
            palm,
            fingers: Some(fingers),
            start_ramp_s: 0.05,
        }),
        duration_s,
        contact_gap_m: sim::scene::DEFAULT_CONTACT_GAP_M,
        numerics: Numerics3dSpec {
            cfl: Some(GRID_3D_MEASURED_CFL),
            grid_shift: None,
        },
    }
}

/// The eight corners of a cube of `edge` about `center`, turned by `rotation`.
fn corners(edge: Real, center: Vec3, rotation: sim::units::Mat3) -> Vec<Vec3> {
    let h = 0.5 * edge;
    (0..8)
        .map(|k| {
            let sign = |bit: usize| if k & bit == 0 { -h } else { h };
            center + rotation * Vec3::new(sign(1), sign(2), sign(4))
        })
        .collect()
}

/// The hand of `fingers` with its wrist at the middle of a plain default tank, turned by
/// `palm_deg`, checked by the simulator's own rules.
fn hand_alone(
    fingers: &[Finger3dSpec],
    palm_deg: [Real; 3],
) -> Result<sim::hand3d::Hand3d, String> {
    let tank = Tank3dSpec::default();
    let middle = [0.5 * tank.width, 0.5 * tank.height, 0.5 * tank.depth];
    let spec = Scene3dSpec {
        dimension: 3,
        tank,
        fluid: Fluid3dSpec::default(),
        object: None,
        hand: Some(Hand3dSpec {
            builtin: None,
            palm: Palm3dSpec {
                position: middle,
                orientation_deg: palm_deg,
                ..Palm3dSpec::default()
            },
            fingers: Some(fingers.to_vec()),
            start_ramp_s: 0.05,
        }),
        duration_s: 1.0,
        contact_gap_m: sim::scene::DEFAULT_CONTACT_GAP_M,
        numerics: Numerics3dSpec::default(),
    };
    let scene = Scene3d::check(&spec).map_err(|e| e.to_string())?;
    scene.hand.ok_or_else(|| "no hand".to_string())
}

/// The fingertips' mean distance along the approach from the wrist at the start (m).
fn mean_tip_reach(fingers: &[Finger3dSpec], palm_deg: [Real; 3]) -> Result<Real, String> {
    let hand = hand_alone(fingers, palm_deg)?;
    let tips = hand.tips_at(0.0);
    let d = hand.rotation.x_axis;
    Ok(tips.iter().map(|t| (*t - hand.wrist).dot(d)).sum::<Real>() / tips.len() as Real)
}

/// The aperture of a 3D hand at the start: the mean fingertip position across the palm of the
/// fingers on the fingers' side less that of the fingers on the thumb's side (m).
pub fn aperture_3d(hand: &sim::hand3d::Hand3d) -> Real {
    let tips = hand.tips_at(0.0);
    let across = hand.rotation.y_axis;
    let mean = |positive: bool| {
        let side: Vec<Real> = hand
            .fingers
            .iter()
            .zip(&tips)
            .filter(|(f, _)| (f.base.y > 0.0) == positive)
            .map(|(_, t)| (*t - hand.wrist).dot(across))
            .collect();
        side.iter().sum::<Real>() / side.len().max(1) as Real
    };
    mean(true) - mean(false)
}

/// `fingers` in the preshape of proximal angle `a` and distal bend `b` (degrees), each finger
/// at `[s a, -s b]` with `s` its side's sign (the thumb's side mirrored).
pub fn symmetric_preshape(fingers: &[Finger3dSpec], a: Real, b: Real) -> Vec<Finger3dSpec> {
    fingers
        .iter()
        .map(|f| {
            let s = f.base[1].signum();
            Finger3dSpec {
                joints_deg: [s * a, -s * b],
                ..f.clone()
            }
        })
        .collect()
}

/// The proximal angle `a` in [0, 90] deg at which every finger at `[s a, -s b]` opens the hand
/// to `aperture`, by bisection (the aperture grows with `a` over that range) from the smallest
/// angle, in steps of 5 degrees, at which the fingers do not overlap.
pub fn proximal_for_aperture(
    fingers: &[Finger3dSpec],
    palm_deg: [Real; 3],
    b: Real,
    aperture: Real,
) -> Option<Real> {
    let at = |a: Real| {
        hand_alone(&symmetric_preshape(fingers, a, b), palm_deg)
            .ok()
            .map(|h| aperture_3d(&h) - aperture)
    };
    let mut lo = (0..=18)
        .map(|k| 5.0 * k as Real)
        .find(|a| at(*a).is_some())?;
    let mut hi = 90.0;
    if at(lo)? > 0.0 || at(hi)? < 0.0 {
        return None;
    }
    for _ in 0..50 {
        let mid = 0.5 * (lo + hi);
        if at(mid)? < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

/// The aperture of the symmetric preshape of one distal bend as a table over the proximal
/// angle, for inverting many times: the 3D approach answer builds a hand at every point its
/// search and refinement visit. The design keeps [`proximal_for_aperture`]'s bisection, so
/// that the committed datasets regenerate to the last digit.
#[derive(Debug, Clone, PartialEq)]
pub struct ApertureCurve {
    proximal_deg: Vec<Real>,
    aperture: Vec<Real>,
}

/// The table's step in the proximal angle (degrees). The aperture's curvature over it leaves
/// the interpolation within about a micrometre.
const APERTURE_CURVE_STEP_DEG: Real = 0.25;

impl ApertureCurve {
    /// The table of `fingers` at distal bend `b` (degrees) over the proximal angles in
    /// [0, 90] at which the fingers do not overlap; `None` when there are none, or when the
    /// aperture does not grow with the angle there.
    pub fn new(fingers: &[Finger3dSpec], b: Real) -> Option<Self> {
        const DOWN: [Real; 3] = [0.0, 0.0, -90.0];
        let n = (90.0 / APERTURE_CURVE_STEP_DEG).round() as usize;
        let (mut proximal_deg, mut aperture) = (Vec::new(), Vec::new());
        for k in 0..=n {
            let a = APERTURE_CURVE_STEP_DEG * k as Real;
            match hand_alone(&symmetric_preshape(fingers, a, b), DOWN) {
                Ok(h) => {
                    proximal_deg.push(a);
                    aperture.push(aperture_3d(&h));
                }
                // The overlapping angles lie below the first that checks.
                Err(_) if proximal_deg.is_empty() => {}
                Err(_) => break,
            }
        }
        let growing = aperture.windows(2).all(|w| w[1] > w[0]);
        (proximal_deg.len() >= 2 && growing).then_some(ApertureCurve {
            proximal_deg,
            aperture,
        })
    }

    /// The proximal angle (degrees) that opens the hand to `aperture` (m), by linear
    /// interpolation; `None` outside the table.
    pub fn proximal_for(&self, aperture: Real) -> Option<Real> {
        let k = self.aperture.partition_point(|v| *v < aperture);
        if k == 0 {
            return (aperture == self.aperture[0]).then_some(self.proximal_deg[0]);
        }
        if k == self.aperture.len() {
            return None;
        }
        let (a0, a1) = (self.aperture[k - 1], self.aperture[k]);
        let t = (aperture - a0) / (a1 - a0);
        Some(self.proximal_deg[k - 1] + t * (self.proximal_deg[k] - self.proximal_deg[k - 1]))
    }
}

/// Most steps back [`place_clear_of_contact`] takes.
const MAX_RETREATS: usize = 40;

/// Moves the palm back along the approach `d`, `step` at a time, until the hand starts `step`
/// beyond the contact gap from the cube and reaches the gap no sooner than
/// `earliest_contact_s` by its kinematics; a scene still refused is left for the simulator to
/// refuse.
fn place_clear_of_contact(spec: &mut Scene3dSpec, d: Vec3, step: Real, earliest_contact_s: Real) {
    for _ in 0..MAX_RETREATS {
        if clear_of_contact(spec, step, earliest_contact_s) {
            return;
        }
        let Some(hand) = spec.hand.as_mut() else {
            return;
        };
        hand.palm.position = (Vec3::from(hand.palm.position) - d * step).to_array();
    }
}

fn clear_of_contact(spec: &Scene3dSpec, clearance: Real, earliest_contact_s: Real) -> bool {
    let contact = spec.contact_gap_m;
    // Checked with a vanishing gap, so that a start inside the gap is measured, not refused.
    let mut probe = spec.clone();
    probe.contact_gap_m = 1e-9;
    let Ok(scene) = Scene3d::check(&probe) else {
        return false;
    };
    if scene.gap_at(0.0).is_none_or(|g| g < contact + clearance) {
        return false;
    }
    let n = 25;
    (0..=n)
        .map(|k| earliest_contact_s * k as Real / n as Real)
        .all(|t| scene.gap_at(t).is_some_and(|g| g > contact))
}

#[cfg(test)]
mod tests {
    use super::*;

    const DOWN: [Real; 3] = [0.0, 0.0, -90.0];

    /// The aperture solve inverts the kinematics: the built-in hands' own preshape (55, 55)
    /// has its own aperture, turned palms included; an aperture no angle reaches has none.
    #[test]
    fn the_3d_aperture_solve_inverts_the_kinematics() {
        for hand in [BuiltinHand::FiveFinger, BuiltinHand::Pinch] {
            let fingers = builtin_fingers(hand);
            for palm in [DOWN, [15.0, -8.0, -95.0]] {
                let h =
                    hand_alone(&symmetric_preshape(&fingers, 55.0, 55.0), palm).expect("checks");
                let target = aperture_3d(&h);
                let a = proximal_for_aperture(&fingers, palm, 55.0, target).expect("reachable");
                assert!((a - 55.0).abs() < 1e-9, "{hand:?} {palm:?}: {a}");
            }
            assert!(proximal_for_aperture(&fingers, DOWN, 55.0, 5.0).is_none());
        }
    }

    /// The tabulated inverse agrees with the bisection to a small fraction of a degree (the
    /// aperture to a micrometre) over the approach map's families and apertures, and refuses
    /// an aperture out of reach.
    #[test]
    fn the_aperture_table_inverts_as_the_bisection_does() {
        let fingers = builtin_fingers(BuiltinHand::FiveFinger);
        for b in [35.0, 55.0, 65.0] {
            let curve = ApertureCurve::new(&fingers, b).expect("a table");
            for aperture in [0.22, 0.26, 0.3, 0.34] {
                let exact = proximal_for_aperture(&fingers, DOWN, b, aperture).expect("reachable");
                let table = curve.proximal_for(aperture).expect("in the table");
                assert!(
                    (table - exact).abs() < 1e-3,
                    "{b} {aperture}: {table} vs {exact}"
                );
                let h = hand_alone(&symmetric_preshape(&fingers, table, b), DOWN).expect("checks");
                assert!((aperture_3d(&h) - aperture).abs() < 2e-6, "{b} {aperture}");
            }
            assert!(curve.proximal_for(5.0).is_none());
        }
    }
}
