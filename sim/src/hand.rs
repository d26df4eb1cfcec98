//! Kinematics of the two-finger, two-link planar hand (contract section 2, thesis eqs. 4.5-4.6 and
//! 6.17-6.19): the pose, velocity and acceleration of every link at any time, exactly.
//!
//! Links are numbered `PALM`, `LEFT_PROXIMAL`, `LEFT_DISTAL`, `RIGHT_PROXIMAL`, `RIGHT_DISTAL`.
//! Each link's frame has its origin at the joint it turns about and its x axis along the link;
//! the palm's frame is at the wrist with x along the approach direction.

use crate::geometry::box_sdf;
use crate::units::{perp, rotate, unit, Frame, Real, Vec2};

pub const PALM: usize = 0;
pub const LEFT_PROXIMAL: usize = 1;
pub const LEFT_DISTAL: usize = 2;
pub const RIGHT_PROXIMAL: usize = 3;
pub const RIGHT_DISTAL: usize = 4;
pub const LINK_COUNT: usize = 5;

/// The checked hand of a scene (angles in radians).
#[derive(Debug, Clone, PartialEq)]
pub struct Hand {
    pub wrist: Vec2,
    /// Approach direction (rad from +x).
    pub approach: Real,
    /// Distance between the finger bases (m).
    pub palm_width: Real,
    /// Palm speed along the approach direction (m/s).
    pub palm_speed: Real,
    /// Proximal and distal link lengths (m).
    pub links: [Real; 2],
    pub thickness: Real,
    /// `[t1, t2, t3, t4]` at t = 0 (rad).
    pub joints: [Real; 4],
    /// Joint speeds after the start ramp (rad/s).
    pub joint_speeds: [Real; 4],
    /// Duration of the smooth start (s); 0 is impulsive.
    pub start_ramp: Real,
}

/// A link's rigid motion at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LinkState {
    pub origin: Vec2,
    pub angle: Real,
    pub velocity: Vec2,
    pub acceleration: Vec2,
    /// Angular velocity (rad/s, counter-clockwise).
    pub omega: Real,
    /// Angular acceleration (rad/s^2).
    pub alpha: Real,
}

impl LinkState {
    /// World position of a point fixed at `local` in this link's frame.
    #[inline]
    pub fn position(&self, local: Vec2) -> Vec2 {
        self.origin + rotate(local, self.angle)
    }

    /// The link's frame, for placing many points at one instant.
    pub fn frame(&self) -> Frame {
        Frame::new(self.origin, self.angle)
    }

    /// Velocity `v_o + omega z x r` of that point.
    #[inline]
    pub fn velocity_at(&self, local: Vec2) -> Vec2 {
        self.velocity + perp(rotate(local, self.angle)) * self.omega
    }

    /// Acceleration `a_o + alpha z x r - omega^2 r` of that point.
    #[inline]
    pub fn acceleration_at(&self, local: Vec2) -> Vec2 {
        let r = rotate(local, self.angle);
        self.acceleration + perp(r) * self.alpha - r * (self.omega * self.omega)
    }

    /// The state of a link hinged at `local` of this one, turning at `angle`, `omega`, `alpha`.
    fn child(&self, local: Vec2, angle: Real, omega: Real, alpha: Real) -> LinkState {
        LinkState {
            origin: self.position(local),
            angle,
            velocity: self.velocity_at(local),
            acceleration: self.acceleration_at(local),
            omega,
            alpha,
        }
    }
}

/// Every link's frame at the states `links`.
pub fn link_frames(links: &[LinkState; LINK_COUNT]) -> [Frame; LINK_COUNT] {
    std::array::from_fn(|k| links[k].frame())
}

/// The start ramp: speed factor `s(t)` rising from 0 to 1 as `(1 - cos(pi t / T)) / 2`, its
/// integral `S(t)` (the distance factor) and its derivative.
pub(crate) fn ramp(t: Real, duration: Real) -> (Real, Real, Real) {
    use std::f64::consts::PI;
    if duration <= 0.0 {
        return (1.0, t, 0.0);
    }
    if t >= duration {
        return (1.0, t - 0.5 * duration, 0.0);
    }
    let w = PI / duration;
    let s = 0.5 * (1.0 - (w * t).cos());
    let integral = 0.5 * t - 0.5 * (w * t).sin() / w;
    let ds = 0.5 * w * (w * t).sin();
    (s, integral, ds)
}

impl Hand {
    /// Joint angles at time `t` (rad).
    pub fn joints_at(&self, t: Real) -> [Real; 4] {
        let (_, dist, _) = ramp(t, self.start_ramp);
        std::array::from_fn(|k| self.joints[k] + self.joint_speeds[k] * dist)
    }

    /// Every link's state at time `t`.
    pub fn links_at(&self, t: Real) -> [LinkState; LINK_COUNT] {
        let (s, dist, ds) = ramp(t, self.start_ramp);
        let d = unit(self.approach);
        let palm = LinkState {
            origin: self.wrist + d * (self.palm_speed * dist),
            angle: self.approach,
            velocity: d * (self.palm_speed * s),
            acceleration: d * (self.palm_speed * ds),
            omega: 0.0,
            alpha: 0.0,
        };
        let q: [Real; 4] = std::array::from_fn(|k| self.joints[k] + self.joint_speeds[k] * dist);
        let w: [Real; 4] = std::array::from_fn(|k| self.joint_speeds[k] * s);
        let a: [Real; 4] = std::array::from_fn(|k| self.joint_speeds[k] * ds);
        let half = 0.5 * self.palm_width;
        // Palm frame: x along the approach, y towards the left finger.
        let left_base = Vec2::new(0.0, half);
        let right_base = Vec2::new(0.0, -half);
        let elbow = Vec2::new(self.links[0], 0.0);
        let lp = palm.child(left_base, self.approach + q[0], w[0], a[0]);
        let ld = lp.child(elbow, lp.angle + q[1], w[0] + w[1], a[0] + a[1]);
        let rp = palm.child(right_base, self.approach + q[2], w[2], a[2]);
        let rd = rp.child(elbow, rp.angle + q[3], w[2] + w[3], a[2] + a[3]);
        [palm, lp, ld, rp, rd]
    }

    /// The fingertips `[left, right]` at time `t`: the far ends of the distal links.
    pub fn tips_at(&self, t: Real) -> [Vec2; 2] {
        let l = self.links_at(t);
        let tip = Vec2::new(self.links[1], 0.0);
        [l[LEFT_DISTAL].position(tip), l[RIGHT_DISTAL].position(tip)]
    }

    /// The aperture: distance between the fingertips (m).
    pub fn aperture_at(&self, t: Real) -> Real {
        let [a, b] = self.tips_at(t);
        (a - b).length()
    }

    /// Side of a link's line on which its body lies: +1 (local +y) for the left finger, -1 for
    /// the right, so that the kinematic line, which carries the fingertip, is each finger's
    /// grasping surface (the face towards the other finger) and the body lies behind it.
    pub fn outer_side(link: usize) -> Real {
        match link {
            LEFT_PROXIMAL | LEFT_DISTAL => 1.0,
            RIGHT_PROXIMAL | RIGHT_DISTAL => -1.0,
            _ => 0.0,
        }
    }

    /// Points on the outline of every hand bar, `(link, local)`, about `dx / 4` apart: used to
    /// measure the gap between the hand and the object.
    pub fn outline(&self, dx: Real) -> Vec<(usize, Vec2)> {
        let step = 0.25 * dx;
        let mut out = Vec::new();
        for (link, c, h) in self.bars() {
            let corners = [
                c + Vec2::new(-h.x, -h.y),
                c + Vec2::new(h.x, -h.y),
                c + Vec2::new(h.x, h.y),
                c + Vec2::new(-h.x, h.y),
            ];
            for k in 0..4 {
                let (a, b) = (corners[k], corners[(k + 1) % 4]);
                let n = ((b - a).length() / step).ceil().max(1.0) as usize;
                for i in 0..n {
                    out.push((link, a + (b - a) * (i as Real / n as Real)));
                }
            }
        }
        out
    }

    /// The smallest value of a signed distance `sdf` over `outline` placed by the link states
    /// `links`: the hand's gap to whatever `sdf` describes.
    pub fn outline_distance(
        outline: &[(usize, Vec2)],
        links: &[LinkState; LINK_COUNT],
        sdf: impl Fn(Vec2) -> Real,
    ) -> Real {
        let frames = link_frames(links);
        outline
            .iter()
            .map(|(l, p)| sdf(frames[*l].to_world(*p)))
            .fold(Real::INFINITY, Real::min)
    }

    /// The distance between the two fingers (m) for link states `links`: the nearest point of
    /// either finger's `outline` to the other finger's bars, negative where they overlap. The
    /// palm joins the fingers' bases and is not counted.
    pub fn finger_gap(&self, outline: &[(usize, Vec2)], links: &[LinkState; LINK_COUNT]) -> Real {
        let bars = self.bars();
        let side = |link: usize| match link {
            LEFT_PROXIMAL | LEFT_DISTAL => Some(0),
            RIGHT_PROXIMAL | RIGHT_DISTAL => Some(1),
            _ => None,
        };
        let frames = link_frames(links);
        let mut gap = Real::INFINITY;
        for (link, p) in outline {
            let Some(mine) = side(*link) else { continue };
            let world = frames[*link].to_world(*p);
            for (other, c, h) in &bars {
                if side(*other).is_some_and(|s| s != mine) {
                    gap = gap.min(box_sdf(frames[*other].to_local(world), *c, *h));
                }
            }
        }
        gap
    }

    /// Each solid bar as `(link, local box centre, local half extents)`: the palm, a bar as
    /// thick as the fingers behind the wrist line and as wide as the fingers' outer faces at
    /// their bases, and the four link bars, each lying behind its link's line.
    pub fn bars(&self) -> [(usize, Vec2, Vec2); LINK_COUNT] {
        let t = self.thickness;
        let bar = |link: usize, len: Real| {
            (
                link,
                Vec2::new(0.5 * len, 0.5 * t * Self::outer_side(link)),
                Vec2::new(0.5 * len, 0.5 * t),
            )
        };
        [
            (
                PALM,
                Vec2::new(-0.5 * t, 0.0),
                Vec2::new(0.5 * t, 0.5 * self.palm_width + t),
            ),
            bar(LEFT_PROXIMAL, self.links[0]),
            bar(LEFT_DISTAL, self.links[1]),
            bar(RIGHT_PROXIMAL, self.links[0]),
            bar(RIGHT_DISTAL, self.links[1]),
        ]
    }

    /// The hinge fillets that close the wedge a bent joint opens between two bars on their
    /// outer side: `(link it moves with, the link whose line bounds it)`. Each is the part of
    /// the disc of radius `thickness` about the joint that lies on the outer side of both
    /// links' lines (at a base: on the outer side of the finger and in front of the palm).
    pub fn fillets() -> [(usize, usize); 4] {
        [
            (LEFT_PROXIMAL, PALM),
            (LEFT_DISTAL, LEFT_PROXIMAL),
            (RIGHT_PROXIMAL, PALM),
            (RIGHT_DISTAL, RIGHT_PROXIMAL),
        ]
    }

    /// Whether world point `p` lies in the fillet of `(link, other)` for link frames `frames`,
    /// and its signed distance to the fillet (an intersection of a disc and two half-planes).
    pub fn fillet_sdf(
        &self,
        frames: &[Frame; LINK_COUNT],
        link: usize,
        other: usize,
        p: Vec2,
    ) -> Real {
        let side = Self::outer_side(link);
        let own = frames[link].to_local(p);
        let theirs = frames[other].to_local(p);
        let disc = own.length() - self.thickness;
        // Outside a half-plane is positive distance.
        let behind_own = -side * own.y;
        let beside_other = if other == PALM {
            let base = frames[other].to_local(frames[link].origin());
            -(theirs.x - base.x)
        } else {
            -side * theirs.y
        };
        disc.max(behind_own).max(beside_other)
    }

    /// The largest speed any point of the hand reaches over `[0, duration]` (m/s), from the
    /// exact kinematics sampled finely; it sets the artificial sound speed.
    pub fn max_point_speed(&self, duration: Real) -> Real {
        self.max_over_corners(0.0, duration, 201, |l, x| l.velocity_at(x).length())
    }

    /// The largest acceleration of any corner of the hand's bars at `samples` instants spread
    /// over `[t0, t1]` (m/s^2): the start ramp's, the joints' angular accelerations and the
    /// links' centripetal terms.
    pub fn max_point_acceleration(&self, t0: Real, t1: Real, samples: usize) -> Real {
        self.max_over_corners(t0, t1, samples, |l, x| l.acceleration_at(x).length())
    }

    /// The largest `value(link state, corner)` over every corner of the hand's bars at
    /// `samples` instants spread evenly over `[t0, t1]` (ends included).
    fn max_over_corners(
        &self,
        t0: Real,
        t1: Real,
        samples: usize,
        value: impl Fn(&LinkState, Vec2) -> Real,
    ) -> Real {
        let n = samples.max(2) - 1;
        let mut max: Real = 0.0;
        for i in 0..=n {
            let t = t0 + (t1 - t0) * i as Real / n as Real;
            let links = self.links_at(t);
            for (link, c, h) in self.bars() {
                for corner in [
                    c + Vec2::new(h.x, h.y),
                    c + Vec2::new(h.x, -h.y),
                    c + Vec2::new(-h.x, h.y),
                    c + Vec2::new(-h.x, -h.y),
                ] {
                    max = max.max(value(&links[link], corner));
                }
            }
        }
        max
    }
}

/// Signed distance from a world point to the hand whose links are at `links` (m).
pub fn hand_sdf(hand: &Hand, links: &[LinkState; LINK_COUNT], p: Vec2) -> Real {
    hand_sdf_link(hand, &link_frames(links), p).0
}

/// The signed distance to the hand and the link whose part (bar or fillet) is nearest, for the
/// links' frames (`link_frames`, computed once per pose).
pub fn hand_sdf_link(hand: &Hand, frames: &[Frame; LINK_COUNT], p: Vec2) -> (Real, usize) {
    let mut best = (Real::INFINITY, 0);
    for (link, c, h) in hand.bars() {
        let d = box_sdf(frames[link].to_local(p), c, h);
        if d < best.0 {
            best = (d, link);
        }
    }
    for (link, other) in Hand::fillets() {
        let d = hand.fillet_sdf(frames, link, other, p);
        if d < best.0 {
            best = (d, link);
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::cross;

    fn example() -> Hand {
        Hand {
            wrist: Vec2::new(0.5, 0.7),
            approach: (-90.0f64).to_radians(),
            palm_width: 0.04,
            palm_speed: 0.0,
            links: [0.14, 0.12],
            thickness: 0.03,
            joints: [55f64, -55.0, -55.0, 55.0].map(|d| d.to_radians()),
            joint_speeds: [-0.4, 0.0, 0.4, 0.0],
            start_ramp: 0.05,
        }
    }

    /// contract section 2: tips level with the square's top face, 3.5 cm to each side of it.
    #[test]
    fn example_tips_straddle_the_square() {
        let [l, r] = example().tips_at(0.0);
        assert!(
            (l.y - 0.5).abs() < 1e-3 && (r.y - 0.5).abs() < 1e-3,
            "{l} {r}"
        );
        assert!((l.x - 0.6 - 0.0347).abs() < 1e-3, "left tip {l}");
        assert!((0.4 - r.x - 0.0347).abs() < 1e-3, "right tip {r}");
    }

    /// Velocities are the time derivative of positions (central difference).
    #[test]
    fn velocity_and_acceleration_are_derivatives() {
        let mut h = example();
        h.palm_speed = 0.07;
        h.joint_speeds = [-0.4, 0.3, 0.5, -0.2];
        let local = Vec2::new(0.1, 0.01);
        for &t in &[0.01, 0.03, 0.2] {
            let eps = 1e-6;
            for link in 0..LINK_COUNT {
                let x = |t| h.links_at(t)[link].position(local);
                let v = |t| h.links_at(t)[link].velocity_at(local);
                let fd_v = (x(t + eps) - x(t - eps)) / (2.0 * eps);
                let fd_a = (v(t + eps) - v(t - eps)) / (2.0 * eps);
                let s = h.links_at(t)[link];
                assert!(
                    (fd_v - s.velocity_at(local)).length() < 1e-7,
                    "v link {link}"
                );
                assert!(
                    (fd_a - s.acceleration_at(local)).length() < 1e-5,
                    "a link {link}"
                );
            }
        }
    }

    /// The mirrored preshape `[-t3, -t4, -t1, -t2]` mirrors the tips about the approach axis.
    #[test]
    fn mirror_preshape_mirrors_tips() {
        let mut h = example();
        h.joints = [40f64, -20.0, -70.0, 35.0].map(|d| d.to_radians());
        let mut m = h.clone();
        m.joints = [-h.joints[2], -h.joints[3], -h.joints[0], -h.joints[1]];
        let [l, r] = h.tips_at(0.0);
        let [ml, mr] = m.tips_at(0.0);
        let mirror = |p: Vec2| Vec2::new(2.0 * 0.5 - p.x, p.y);
        assert!((mirror(l) - mr).length() < 1e-12 && (mirror(r) - ml).length() < 1e-12);
        // The left finger is on the counter-clockwise side of the approach direction.
        let d = unit(h.approach);
        assert!(cross(d, l - h.wrist) > 0.0);
    }
}
