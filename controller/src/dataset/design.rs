//! The sampling design: a Latin hypercube over documented ranges, a pure function of the map,
//! the seed and the sample count (ChaCha8, portable across platforms), so any share of it can
//! be computed alone.

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use sim::scene::spec::{HandSpec, Method, ObjectSpec, ShapeKind};
use sim::scene::{Preset, SceneSpec};
use sim::units::Real;

/// The method new datasets are simulated with unless told otherwise: the incompressible grid,
/// whose moments converge with resolution (docs/accuracy-and-cost.md).
pub const DATASET_METHOD: Method = Method::Grid;

/// Which inverse map a dataset serves (thesis section 5.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum MapKind {
    /// Case 1: desired moment, object and palm pose -> the four joint angles.
    Preshape,
    /// Case 2: desired moment, object and a given preshape -> palm position, approach angle
    /// and aperture.
    Approach,
}

impl MapKind {
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "preshape" => Some(MapKind::Preshape),
            "approach" => Some(MapKind::Approach),
            _ => None,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            MapKind::Preshape => "preshape",
            MapKind::Approach => "approach",
        }
    }
}

/// The ranges sampled, all uniform (degrees and metres). The hand is the example scene's (links
/// 0.14 and 0.12 m, thickness 0.03 m, palm width 0.04 m, base joints closing at 0.4 rad/s) and
/// the ranges contain the example scene's neighbourhood. The palm is placed relative to the
/// object so that the fingers straddle it: the fingertips' aperture exceeds the object's width
/// across the approach by `aperture_margin`, and the fingertips reach `tip_depth` past the
/// object's face towards the hand.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Ranges {
    /// Share of rectangles; the rest are circles.
    pub rectangle_share: Real,
    pub rectangle_width: [Real; 2],
    pub rectangle_height: [Real; 2],
    pub circle_radius: [Real; 2],
    pub object_x: [Real; 2],
    pub object_y: [Real; 2],
    pub object_angle_deg: [Real; 2],
    pub approach_deg: [Real; 2],
    /// Offset of the palm's axis from the object's centre, across the approach (m).
    pub lateral_offset: [Real; 2],
    /// How far the fingertips reach past the object's face towards the hand (m).
    pub tip_depth: [Real; 2],
    /// Aperture minus the object's width across the approach (m).
    pub aperture_margin: [Real; 2],
    /// Preshape map: the left distal angle t2 and the right distal angle t4.
    pub distal_deg: [[Real; 2]; 2],
    /// Preshape map: the base angles are `a + s` and `-(a - s)` for an asymmetry `s`.
    pub base_asymmetry_deg: [Real; 2],
    /// Approach map: the preshape families, each a distal bend `b` (t2 = -b, t4 = b).
    pub distal_bends_deg: Vec<Real>,
    /// Simulated time limit per sample (s).
    pub duration_s: Real,
    /// A sample whose fingers touch the object sooner than this is not usable: too little
    /// approach to carry a moment beyond the start transient (s).
    pub min_contact_time_s: Real,
    /// When set, the palm is moved back along the approach, in steps of this size (m), until
    /// the fingers start this far beyond `numerics.contact_gap_m` from the object and reach the
    /// contact gap no sooner than 1.2 `min_contact_time_s` by their kinematics; so few design
    /// points are refused or touch too early. Absent in datasets made before it (the palm
    /// was then placed as the ranges say, and 12-26% of the samples were refused).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start_clearance_m: Option<Real>,
}

impl Default for Ranges {
    fn default() -> Self {
        Ranges {
            rectangle_share: 0.7,
            rectangle_width: [0.14, 0.24],
            rectangle_height: [0.14, 0.24],
            circle_radius: [0.07, 0.12],
            object_x: [0.45, 0.55],
            object_y: [0.35, 0.42],
            object_angle_deg: [-20.0, 20.0],
            approach_deg: [-110.0, -70.0],
            lateral_offset: [-0.04, 0.04],
            tip_depth: [-0.01, 0.04],
            aperture_margin: [0.04, 0.12],
            distal_deg: [[-75.0, -30.0], [30.0, 75.0]],
            base_asymmetry_deg: [-8.0, 8.0],
            distal_bends_deg: vec![30.0, 40.0, 50.0, 55.0, 60.0, 70.0],
            duration_s: 1.0,
            min_contact_time_s: 0.1,
            start_clearance_m: Some(0.005),
        }
    }
}

/// A design: which map, how many samples, from which seed, simulated by which method at which
/// preset.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Design {
    pub map: MapKind,
    pub samples: usize,
    pub seed: u64,
    pub method: Method,
    pub preset: Preset,
    pub ranges: Ranges,
    /// A 3D design's ranges (since 0.4.10): when present, every sample is a 3D scene on the
    /// grid and `ranges` is not read.
    pub ranges_3d: Option<super::design3d::Ranges3d>,
}

/// Number of design dimensions: enough for both maps in 2D (13) and in 3D (10 for the cube and
/// the palm, two per finger of the five-finger hand). A dimension's values do not depend on
/// how many there are, so the 2D designs made with 13 are unchanged.
pub(crate) const DIMS: usize = 20;

impl Design {
    /// The unit-cube point of every sample: a Latin hypercube, each dimension an independent
    /// seeded permutation of the `samples` strata with a seeded jitter inside each stratum.
    pub fn unit_points(&self) -> Vec<[Real; DIMS]> {
        let n = self.samples;
        let perms: Vec<Vec<usize>> = (0..DIMS)
            .map(|d| {
                let mut rng = ChaCha8Rng::seed_from_u64(
                    self.seed ^ (0x9E37_79B9_7F4A_7C15u64.wrapping_mul(d as u64 + 1)),
                );
                let mut strata: Vec<usize> = (0..n).collect();
                strata.shuffle(&mut rng);
                strata
            })
            .collect();
        (0..n)
            .map(|index| {
                std::array::from_fn(|d| {
                    let mut jit = ChaCha8Rng::seed_from_u64(
                        self.seed
                            .wrapping_add(1 + d as u64 * 1_000_003 + index as u64 * 7_919),
                    );
                    let u: Real = jit.random();
                    (perms[d][index] as Real + u) / n as Real
                })
            })
            .collect()
    }

    /// The scene of a design point, or why it has none (an aperture the preshape cannot reach).
    pub fn scene(&self, u: &[Real; DIMS]) -> Result<SceneSpec, String> {
        let r = &self.ranges;
        let lerp = |range: [Real; 2], t: Real| range[0] + (range[1] - range[0]) * t;
        let center = [lerp(r.object_x, u[3]), lerp(r.object_y, u[4])];
        let object = if u[0] < r.rectangle_share {
            ObjectSpec {
                shape: ShapeKind::Rectangle,
                width: Some(lerp(r.rectangle_width, u[1])),
                height: Some(lerp(r.rectangle_height, u[2])),
                center,
                angle_deg: lerp(r.object_angle_deg, u[5]),
                ..ObjectSpec::default()
            }
        } else {
            ObjectSpec {
                shape: ShapeKind::Circle,
                width: None,
                height: None,
                cells_per_face: None,
                radius: Some(lerp(r.circle_radius, u[1])),
                center,
                ..ObjectSpec::default()
            }
        };
        let approach = lerp(r.approach_deg, u[6]).to_radians();
        let d = sim::units::unit(approach);
        let n = sim::units::perp(d);
        // The object's extent along the approach (towards the hand) and across it.
        let outline = object_outline(&object);
        let c = sim::units::Vec2::from(center);
        let support = outline
            .iter()
            .map(|p| (*p - c).dot(-d))
            .fold(0.0, Real::max);
        let across = outline
            .iter()
            .map(|p| (*p - c).dot(n).abs())
            .fold(0.0, Real::max);
        let aperture = 2.0 * across + lerp(r.aperture_margin, u[9]);
        let (b_left, b_right, asym) = match self.map {
            MapKind::Preshape => (
                -lerp(r.distal_deg[0], u[10]),
                lerp(r.distal_deg[1], u[11]),
                lerp(r.base_asymmetry_deg, u[12]),
            ),
            MapKind::Approach => {
                let k = ((u[10] * r.distal_bends_deg.len() as Real) as usize)
                    .min(r.distal_bends_deg.len() - 1);
                (r.distal_bends_deg[k], r.distal_bends_deg[k], 0.0)
            }
        };
        let mut hand = HandSpec::default();
        hand.palm.approach_deg = approach.to_degrees();
        let b = 0.5 * (b_left + b_right);
        let a = base_angle_for_aperture(&hand, b, aperture).ok_or_else(|| {
            format!("aperture {aperture:.3} m is out of reach with distal bend {b:.1} deg")
        })?;
        hand.joints_deg = [a + asym, -b_left, -(a - asym), b_right];
        // Place the palm: the fingertips' mean reach along the approach ends `tip_depth` past
        // the object's face, the palm's axis `lateral_offset` beside the centre.
        hand.palm.position = [0.0, 0.0];
        let reach = tip_reach(&hand, d);
        let palm =
            c - d * (support + reach - lerp(r.tip_depth, u[8])) + n * lerp(r.lateral_offset, u[7]);
        hand.palm.position = palm.to_array();
        let mut spec = SceneSpec {
            object: Some(object),
            hand: Some(hand),
            duration_s: r.duration_s,
            preset: Some(self.preset),
            ..SceneSpec::default()
        };
        spec.numerics.method = self.method;
        if let Some(step) = r.start_clearance_m {
            place_clear_of_contact(&mut spec, d, step, 1.2 * r.min_contact_time_s);
        }
        Ok(spec)
    }
}

/// Most steps back [`place_clear_of_contact`] takes before leaving the scene to be refused.
const MAX_RETREATS: usize = 40;

/// Moves the palm back along the approach `d`, `step` at a time, until the fingers start
/// `step` beyond the contact gap from the object and, by their kinematics, reach the contact
/// gap no sooner than `earliest_contact_s`. A scene still refused after [`MAX_RETREATS`]
/// steps (out of the tank) is left for the simulator to refuse.
fn place_clear_of_contact(
    spec: &mut SceneSpec,
    d: sim::units::Vec2,
    step: Real,
    earliest_contact_s: Real,
) {
    for _ in 0..MAX_RETREATS {
        if clear_of_contact(spec, step, earliest_contact_s) {
            return;
        }
        let Some(hand) = spec.hand.as_mut() else {
            return;
        };
        let p = sim::units::Vec2::from(hand.palm.position) - d * step;
        hand.palm.position = p.to_array();
    }
}

/// Whether the scene's hand starts `clearance` beyond the contact gap and reaches it no
/// sooner than `earliest_contact_s`.
fn clear_of_contact(spec: &SceneSpec, clearance: Real, earliest_contact_s: Real) -> bool {
    let contact = spec.numerics.contact_gap_m;
    // Checked with a vanishing contact gap, so that a start inside the gap is measured, not
    // refused.
    let mut probe = spec.clone();
    probe.numerics.contact_gap_m = 1e-9;
    let Ok(scene) = sim::Scene::check(&probe) else {
        return false;
    };
    if scene.hand.is_none() {
        return true;
    }
    let gap_at = |t: Real| sim::contact::gap_at(&scene, t);
    if gap_at(0.0).is_none_or(|g| g < contact + clearance) {
        return false;
    }
    let n = 50;
    (0..=n)
        .map(|k| earliest_contact_s * k as Real / n as Real)
        .all(|t| gap_at(t).is_some_and(|g| g > contact))
}

/// Points on an object's outline in the world (the polygon vertices, or the circle sampled).
fn object_outline(o: &ObjectSpec) -> Vec<sim::units::Vec2> {
    let c = sim::units::Vec2::from(o.center);
    match o.shape {
        ShapeKind::Circle => {
            let r = o.radius.unwrap_or(0.1);
            (0..64)
                .map(|k| c + sim::units::unit(std::f64::consts::TAU * k as Real / 64.0) * r)
                .collect()
        }
        _ => {
            let (w, h) = (o.width.unwrap_or(0.2), o.height.unwrap_or(0.2));
            let a = o.angle_deg.to_radians();
            [(-w, -h), (w, -h), (w, h), (-w, h)]
                .iter()
                .map(|(x, y)| c + sim::units::rotate(sim::units::Vec2::new(0.5 * x, 0.5 * y), a))
                .collect()
        }
    }
}

/// The fingertips' mean distance along the approach `d` from a palm at the origin (m).
fn tip_reach(hand: &HandSpec, d: sim::units::Vec2) -> Real {
    let h = to_hand(hand);
    let [l, r] = h.tips_at(0.0);
    0.5 * (l + r).dot(d)
}

fn to_hand(hand: &HandSpec) -> sim::hand::Hand {
    sim::hand::Hand {
        wrist: sim::units::Vec2::new(hand.palm.position[0], hand.palm.position[1]),
        approach: hand.palm.approach_deg.to_radians(),
        palm_width: hand.palm.width,
        palm_speed: 0.0,
        links: hand.links,
        thickness: hand.thickness,
        joints: hand.joints_deg.map(|d: Real| d.to_radians()),
        joint_speeds: [0.0; 4],
        start_ramp: 0.0,
    }
}

/// The fingertip aperture of a symmetric preshape `[a, -b, -a, b]` (degrees) for `hand`.
pub fn aperture_of(hand: &HandSpec, a: Real, b: Real) -> Real {
    aperture_of_spec(&HandSpec {
        joints_deg: [a, -b, -a, b],
        ..hand.clone()
    })
}

/// The fingertip aperture of a hand spec's own preshape (m).
pub fn aperture_of_spec(hand: &HandSpec) -> Real {
    to_hand(hand).aperture_at(0.0)
}

/// The base angle `a` in [0, 90] deg at which `[a, -b, -a, b]` opens to `aperture`, by
/// bisection (the aperture grows with `a` over that range for the bends sampled).
pub fn base_angle_for_aperture(hand: &HandSpec, b: Real, aperture: Real) -> Option<Real> {
    let (mut lo, mut hi) = (0.0, 90.0);
    let f = |a: Real| aperture_of(hand, a, b) - aperture;
    if f(lo) > 0.0 || f(hi) < 0.0 {
        return None;
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if f(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn design(seed: u64, n: usize) -> Design {
        Design {
            map: MapKind::Preshape,
            samples: n,
            seed,
            method: Method::Sph,
            preset: Preset::Fast,
            ranges: Ranges::default(),
            ranges_3d: None,
        }
    }

    /// Every dimension puts exactly one sample in each of the n strata.
    #[test]
    fn latin_hypercube_fills_every_stratum() {
        let d = design(7, 50);
        let pts = d.unit_points();
        for dim in 0..DIMS {
            let mut seen = [false; 50];
            for p in &pts {
                assert!((0.0..1.0).contains(&p[dim]));
                seen[(p[dim] * 50.0) as usize] = true;
            }
            assert!(seen.iter().all(|s| *s), "dimension {dim}");
        }
    }

    #[test]
    fn same_seed_same_design_other_seed_other_design() {
        assert_eq!(design(1, 20).unit_points(), design(1, 20).unit_points());
        assert_ne!(design(1, 20).unit_points(), design(2, 20).unit_points());
    }

    /// The aperture solve hits its target: the example's preshape has its own aperture.
    #[test]
    fn aperture_solve_inverts_the_kinematics() {
        let hand = HandSpec::default();
        let target = aperture_of(&hand, 55.0, 55.0);
        let a = base_angle_for_aperture(&hand, 55.0, target).expect("reachable");
        assert!((a - 55.0).abs() < 1e-9, "{a}");
        assert!(base_angle_for_aperture(&hand, 55.0, 5.0).is_none());
    }
}
