//! Kinematics of the 3D hand (issue 34; thesis section 4.2): a palm and any number of two-link
//! fingers, each bending in its own plane, the pose, velocity and acceleration of every link
//! at any time, exactly. One finger in its plane moves as one finger of the 2D hand
//! ([`crate::hand`]): the same start ramp, the same joint angles counter-clockwise about the
//! plane's normal, the link's body on its outer side of the kinematic line (which carries the
//! fingertip), so a 3D hand whose fingers all bend in the palm's x-y plane is the 2D hand
//! extruded along z (tested).
//!
//! Frames: the palm's at the wrist, x along the approach, y across the palm from the thumb's
//! side to the fingers', z along the row of fingers. A finger's plane holds the palm's x axis
//! and the palm's y axis turned by `plane` about x; its joints turn about the plane's normal.
//! A link's frame: origin at the joint it turns about, x along the link, z the plane's normal.

use crate::hand::ramp;
use crate::scene::spec3d::{BuiltinHand, Finger3dSpec};
use crate::shape3d::{box_sdf, box_surface_points, Pose3d};
use crate::units::{Mat3, Real, Vec3};

/// One finger, in SI units and radians.
#[derive(Debug, Clone, PartialEq)]
pub struct Finger3d {
    pub name: String,
    /// Base joint in the palm's frame (m).
    pub base: Vec3,
    /// Turn of the finger's plane about the palm's x axis (rad).
    pub plane: Real,
    pub links: [Real; 2],
    pub thickness: Real,
    /// Joint angles at the start (rad).
    pub joints: [Real; 2],
    /// Joint speeds after the start ramp (rad/s).
    pub joint_speeds: [Real; 2],
}

impl Finger3d {
    /// The finger's plane in the palm's frame: `(in-plane y axis, normal)`.
    pub fn plane_axes(&self) -> (Vec3, Vec3) {
        let turn = Mat3::from_rotation_x(self.plane);
        (turn * Vec3::Y, turn * Vec3::Z)
    }

    /// +1 when the finger's base lies on the positive side of its plane's y axis (the fingers'
    /// side of the palm), -1 on the other (the thumb's): the side of each link's line its body
    /// lies on. 0 for a base on the palm's middle line, which the scene check refuses.
    pub fn outer_side(&self) -> Real {
        let side = self.base.dot(self.plane_axes().0);
        if side > 0.0 {
            1.0
        } else if side < 0.0 {
            -1.0
        } else {
            0.0
        }
    }
}

/// A rigid link's state: its pose and the motion of its frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Link3d {
    pub pose: Pose3d,
    pub velocity: Vec3,
    pub acceleration: Vec3,
    pub omega: Vec3,
    pub alpha: Vec3,
}

impl Link3d {
    #[inline]
    pub fn position(&self, local: Vec3) -> Vec3 {
        self.pose.to_world(local)
    }

    /// `v_o + omega x r` of the point fixed at `local`.
    pub fn velocity_at(&self, local: Vec3) -> Vec3 {
        self.velocity + self.omega.cross(self.pose.rotation * local)
    }

    /// `a_o + alpha x r + omega x (omega x r)` of that point.
    pub fn acceleration_at(&self, local: Vec3) -> Vec3 {
        let r = self.pose.rotation * local;
        self.acceleration + self.alpha.cross(r) + self.omega.cross(self.omega.cross(r))
    }

    /// The state of a link hinged at `local` of this one, turned from this one's frame by
    /// `turn`, with its own angular velocity and acceleration.
    fn child(&self, local: Vec3, turn: Mat3, omega: Vec3, alpha: Vec3) -> Link3d {
        Link3d {
            pose: Pose3d {
                origin: self.position(local),
                rotation: self.pose.rotation * turn,
            },
            velocity: self.velocity_at(local),
            acceleration: self.acceleration_at(local),
            omega,
            alpha,
        }
    }
}

/// One solid bar of the hand: `(finger, or None for the palm; link 0 or 1; local box centre;
/// half extents)`.
pub type Bar = (Option<usize>, usize, Vec3, Vec3);

/// The checked 3D hand.
#[derive(Debug, Clone, PartialEq)]
pub struct Hand3d {
    pub wrist: Vec3,
    /// The palm's orientation: its columns are the palm's x, y and z axes in the tank.
    pub rotation: Mat3,
    /// The palm's extent across (its y) and along the row (its z) (m).
    pub palm_size: [Real; 2],
    /// Along the approach (m/s).
    pub palm_speed: Real,
    pub fingers: Vec<Finger3d>,
    pub start_ramp: Real,
}

/// The palm and, per finger, its proximal and distal link at one instant.
#[derive(Debug, Clone, PartialEq)]
pub struct Hand3dState {
    pub palm: Link3d,
    pub fingers: Vec<[Link3d; 2]>,
}

impl Hand3d {
    /// The palm's thickness along the approach: the thickest finger's, as the 2D palm's.
    pub fn palm_thickness(&self) -> Real {
        self.fingers
            .iter()
            .map(|f| f.thickness)
            .fold(0.0, Real::max)
    }

    /// Every link's state at time `t`.
    pub fn state_at(&self, t: Real) -> Hand3dState {
        let (s, dist, ds) = ramp(t, self.start_ramp);
        let x = self.rotation * Vec3::X;
        let palm = Link3d {
            pose: Pose3d {
                origin: self.wrist + x * (self.palm_speed * dist),
                rotation: self.rotation,
            },
            velocity: x * (self.palm_speed * s),
            acceleration: x * (self.palm_speed * ds),
            omega: Vec3::ZERO,
            alpha: Vec3::ZERO,
        };
        let fingers = self
            .fingers
            .iter()
            .map(|f| {
                let q = [0, 1].map(|k| f.joints[k] + f.joint_speeds[k] * dist);
                let w = [0, 1].map(|k| f.joint_speeds[k] * s);
                let a = [0, 1].map(|k| f.joint_speeds[k] * ds);
                let plane = Mat3::from_rotation_x(f.plane);
                // The joints turn about the plane's normal, fixed in the palm, which does not
                // turn: the angular velocities add along one axis.
                let n = self.rotation * plane * Vec3::Z;
                let proximal = palm.child(
                    f.base,
                    plane * Mat3::from_rotation_z(q[0]),
                    n * w[0],
                    n * a[0],
                );
                let distal = proximal.child(
                    Vec3::new(f.links[0], 0.0, 0.0),
                    Mat3::from_rotation_z(q[1]),
                    n * (w[0] + w[1]),
                    n * (a[0] + a[1]),
                );
                [proximal, distal]
            })
            .collect();
        Hand3dState { palm, fingers }
    }

    /// The fingertips at time `t`: the far ends of the distal links' lines.
    pub fn tips_at(&self, t: Real) -> Vec<Vec3> {
        let state = self.state_at(t);
        self.fingers
            .iter()
            .zip(&state.fingers)
            .map(|(f, [_, d])| d.position(Vec3::new(f.links[1], 0.0, 0.0)))
            .collect()
    }

    /// Each solid as `(finger or None for the palm, link 0 or 1, local box centre, half
    /// extents)`: the palm behind the wrist plane, each link lying on its outer side of its
    /// line and centred on the finger's plane.
    pub fn bars(&self) -> Vec<Bar> {
        self.each_bar().collect()
    }

    /// The bars of [`Hand3d::bars`] one by one, without collecting them (for per-point work).
    pub fn each_bar(&self) -> impl Iterator<Item = Bar> + '_ {
        let t = self.palm_thickness();
        let palm = (
            None,
            0,
            Vec3::new(-0.5 * t, 0.0, 0.0),
            Vec3::new(
                0.5 * t,
                0.5 * self.palm_size[0] + t,
                0.5 * self.palm_size[1] + t,
            ),
        );
        let links = self.fingers.iter().enumerate().flat_map(|(k, f)| {
            let h = 0.5 * f.thickness;
            f.links.iter().enumerate().map(move |(link, len)| {
                (
                    Some(k),
                    link,
                    Vec3::new(0.5 * len, h * f.outer_side(), 0.0),
                    Vec3::new(0.5 * len, h, h),
                )
            })
        });
        std::iter::once(palm).chain(links)
    }

    /// The link that carries a bar at an instant.
    fn link_of(state: &Hand3dState, finger: Option<usize>, link: usize) -> &Link3d {
        match finger {
            None => &state.palm,
            Some(k) => &state.fingers[k][link],
        }
    }

    /// The signed distance from the tank point `p` to the hand in `state`: its bars and the
    /// hinge fillets that close the wedge a bent joint opens on a finger's outer side.
    pub fn sdf(&self, state: &Hand3dState, p: Vec3) -> Real {
        let bars = self
            .each_bar()
            .map(|(finger, link, c, h)| {
                box_sdf(Self::link_of(state, finger, link).pose.to_local(p), c, h)
            })
            .fold(Real::INFINITY, Real::min);
        (0..self.fingers.len())
            .flat_map(|k| [0, 1].map(|link| self.fillet_sdf(state, k, link, p)))
            .fold(bars, Real::min)
    }

    /// The fillet at finger `k`'s joint `link` (0 its base, 1 between its links), as the 2D
    /// hand's ([`crate::hand::Hand::fillet_sdf`]) extruded across the finger's plane by its
    /// thickness: the part of the cylinder of radius `thickness` about the joint's axis on the
    /// outer side of the link's line and of the link before it (at the base: in front of the
    /// palm). A signed distance exact outside the cylinder's round face, a bound elsewhere.
    pub fn fillet_sdf(&self, state: &Hand3dState, k: usize, link: usize, p: Vec3) -> Real {
        let f = &self.fingers[k];
        let side = f.outer_side();
        let own = state.fingers[k][link].pose.to_local(p);
        let disc = own.truncate().length() - f.thickness;
        let behind_own = -side * own.y;
        let beside_other = if link == 0 {
            -(state.palm.pose.to_local(p).x - f.base.x)
        } else {
            -side * state.fingers[k][0].pose.to_local(p).y
        };
        let across = own.z.abs() - 0.5 * f.thickness;
        disc.max(behind_own).max(beside_other).max(across)
    }

    /// The hand's solids at one instant, placed once, for sampling many points
    /// ([`PlacedHand3d::sample`]).
    pub fn placed(&self, state: Hand3dState) -> PlacedHand3d<'_> {
        let mut solids = Vec::new();
        for (finger, link, c, h) in self.each_bar() {
            let l = Self::link_of(&state, finger, link);
            solids.push(PlacedSolid {
                centre: l.position(c),
                radius: h.length(),
                finger,
                link,
                bar: Some((c, h)),
            });
        }
        for (k, f) in self.fingers.iter().enumerate() {
            for link in 0..2 {
                let l = &state.fingers[k][link];
                solids.push(PlacedSolid {
                    centre: l.pose.origin,
                    radius: f.thickness * (1.25 as Real).sqrt(),
                    finger: Some(k),
                    link,
                    bar: None,
                });
            }
        }
        PlacedHand3d {
            hand: self,
            state,
            solids,
        }
    }

    /// Points on every bar's surface about `step` apart, as `(bar index, local point)`, to
    /// measure gaps with.
    pub fn surface(&self, step: Real) -> Vec<(usize, Vec3)> {
        self.bars()
            .iter()
            .enumerate()
            .flat_map(|(b, (_, _, c, h))| {
                box_surface_points(*c, *h, step)
                    .into_iter()
                    .map(move |p| (b, p))
            })
            .collect()
    }

    /// The `surface` points placed in the tank at `state`.
    pub fn surface_in(&self, state: &Hand3dState, surface: &[(usize, Vec3)]) -> Vec<Vec3> {
        let bars = self.bars();
        surface
            .iter()
            .map(|(b, p)| {
                let (finger, link, _, _) = bars[*b];
                Self::link_of(state, finger, link).position(*p)
            })
            .collect()
    }
}

/// The fingers of a built-in hand (their bases on a palm of the default size, 0.06 x 0.1 m).
///
/// Both are opened around the default 0.2 m cube: 55 degrees at the base joints and -55 at
/// the distal ones (the 2D hand's preshape), 11 and 9 cm links 2 cm thick, the base joints
/// closing at 0.4 rad/s. `five_finger`: index, middle, ring and little finger side by side on
/// the fingers' side, 2.5 cm apart, the thumb opposite the middle of the row (the cylindrical
/// preshape of thesis figure 5.7). `pinch`: index and middle finger 4 cm apart, the thumb
/// opposite between them (figure 5.8).
pub fn builtin_fingers(hand: BuiltinHand) -> Vec<Finger3dSpec> {
    let finger = |name: &str, y: Real, z: Real| {
        // On the thumb's side (y < 0) the angles mirror: positive closes.
        let s = y.signum();
        Finger3dSpec {
            name: name.into(),
            base: [0.0, y, z],
            plane_deg: 0.0,
            links: [0.11, 0.09],
            thickness: 0.02,
            joints_deg: [55.0 * s, -55.0 * s],
            joint_speeds_rad_s: [-0.4 * s, 0.0],
        }
    };
    match hand {
        BuiltinHand::FiveFinger => vec![
            finger("index", 0.03, 0.0375),
            finger("middle", 0.03, 0.0125),
            finger("ring", 0.03, -0.0125),
            finger("little", 0.03, -0.0375),
            finger("thumb", -0.03, 0.0),
        ],
        BuiltinHand::Pinch => vec![
            finger("index", 0.03, 0.02),
            finger("middle", 0.03, -0.02),
            finger("thumb", -0.03, 0.0),
        ],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hand::{LEFT_DISTAL, LEFT_PROXIMAL, RIGHT_DISTAL, RIGHT_PROXIMAL};
    use crate::units::rotation_rpy;

    fn finger(name: &str, y: Real, joints: [Real; 2], speeds: [Real; 2]) -> Finger3d {
        Finger3d {
            name: name.into(),
            base: Vec3::new(0.0, y, 0.0),
            plane: 0.0,
            links: [0.14, 0.12],
            thickness: 0.03,
            joints,
            joint_speeds: speeds,
        }
    }

    /// The 2D example hand as a 3D hand: both fingers in the palm's x-y plane, the palm turned
    /// by the approach angle about z.
    fn planar(h: &crate::hand::Hand) -> Hand3d {
        let half = 0.5 * h.palm_width;
        Hand3d {
            wrist: h.wrist.extend(0.0),
            rotation: rotation_rpy([0.0, 0.0, h.approach]),
            palm_size: [h.palm_width, 0.1],
            palm_speed: h.palm_speed,
            fingers: vec![
                finger(
                    "left",
                    half,
                    [h.joints[0], h.joints[1]],
                    [h.joint_speeds[0], h.joint_speeds[1]],
                ),
                finger(
                    "right",
                    -half,
                    [h.joints[2], h.joints[3]],
                    [h.joint_speeds[2], h.joint_speeds[3]],
                ),
            ],
            start_ramp: h.start_ramp,
        }
    }

    /// A 3D hand whose fingers bend in the palm's x-y plane moves as the 2D hand, link by link
    /// (positions, velocities and accelerations of points on every link, through the ramp).
    #[test]
    fn a_planar_3d_hand_moves_as_the_2d_hand() {
        let spec = crate::scene::parse_spec(crate::scene::EXAMPLE_SCENE_JSON).expect("example");
        let mut spec = spec;
        let hs = spec.hand.as_mut().expect("hand");
        hs.palm.speed = 0.05;
        hs.joint_speeds_rad_s = [-0.4, 0.3, 0.5, -0.2];
        let scene = crate::Scene::check(&spec).expect("checks");
        let h2 = scene.hand.as_ref().expect("hand");
        let h3 = planar(h2);
        let pairs = [
            (0, [LEFT_PROXIMAL, LEFT_DISTAL]),
            (1, [RIGHT_PROXIMAL, RIGHT_DISTAL]),
        ];
        for t in [0.0, 0.013, 0.03, 0.05, 0.2] {
            let (two, three) = (h2.links_at(t), h3.state_at(t));
            for (f, links) in pairs {
                for (k, link) in links.into_iter().enumerate() {
                    let l3 = &three.fingers[f][k];
                    for local in [glam::DVec2::new(0.05, 0.0), glam::DVec2::new(0.1, 0.01)] {
                        let p = l3.position(local.extend(0.0));
                        let v = l3.velocity_at(local.extend(0.0));
                        let a = l3.acceleration_at(local.extend(0.0));
                        let l2 = &two[link];
                        assert!((p.truncate() - l2.position(local)).length() < 1e-14);
                        assert!((v.truncate() - l2.velocity_at(local)).length() < 1e-13);
                        assert!((a.truncate() - l2.acceleration_at(local)).length() < 1e-11);
                        assert!(p.z.abs() < 1e-15 && v.z.abs() < 1e-15 && a.z.abs() < 1e-12);
                    }
                }
            }
        }
    }

    /// In the palm's plane a planar 3D hand is the 2D hand: the same signed distance at every
    /// point outside it, fillets included, and inside it wherever the 2D hand is.
    #[test]
    fn a_planar_3d_hand_has_the_2d_hands_shape_in_its_plane() {
        let spec = crate::scene::parse_spec(crate::scene::EXAMPLE_SCENE_JSON).expect("example");
        let scene = crate::Scene::check(&spec).expect("checks");
        let h2 = scene.hand.as_ref().expect("hand");
        let h3 = planar(h2);
        let (mut outside, mut inside) = (0, 0);
        for t in [0.0, 0.1, 0.3] {
            let (links, state) = (h2.links_at(t), h3.state_at(t));
            for a in 0..120 {
                for b in 0..120 {
                    let p = glam::DVec2::new(
                        0.3 + 0.4 * a as Real / 119.0,
                        0.3 + 0.45 * b as Real / 119.0,
                    );
                    let d2 = crate::hand::hand_sdf(h2, &links, p);
                    let d3 = h3.sdf(&state, p.extend(0.0));
                    if d2 > 0.0 {
                        outside += 1;
                        assert!((d2 - d3).abs() < 1e-12, "t {t} at {p}: 2D {d2}, 3D {d3}");
                    } else {
                        inside += 1;
                        assert!(d3 <= 1e-12, "t {t} at {p}: 2D {d2}, 3D {d3}");
                    }
                }
            }
        }
        assert!(inside > 100 && outside > 1000, "{inside} {outside}");
    }

    /// Velocities and accelerations are the time derivatives of the positions, for fingers in
    /// turned planes on a turned palm that moves.
    #[test]
    fn the_motion_is_the_derivative_of_the_pose() {
        let mut f1 = finger("a", 0.02, [0.6, -0.5], [-0.4, 0.25]);
        f1.plane = 0.4;
        f1.base = Vec3::new(0.0, 0.02, 0.03);
        let mut f2 = finger("b", -0.02, [-0.7, 0.4], [0.5, -0.1]);
        f2.plane = -0.9;
        let hand = Hand3d {
            wrist: Vec3::new(0.3, 0.5, 0.3),
            rotation: rotation_rpy([0.3, -0.4, -1.2]),
            palm_size: [0.06, 0.1],
            palm_speed: 0.07,
            fingers: vec![f1, f2],
            start_ramp: 0.05,
        };
        let local = Vec3::new(0.07, 0.01, -0.005);
        let h = 1e-6;
        for t in [0.01, 0.04, 0.12] {
            let (a, b, c) = (hand.state_at(t - h), hand.state_at(t), hand.state_at(t + h));
            for f in 0..2 {
                for k in 0..2 {
                    let pos = |s: &Hand3dState| s.fingers[f][k].position(local);
                    let vel = |s: &Hand3dState| s.fingers[f][k].velocity_at(local);
                    let dp = (pos(&c) - pos(&a)) / (2.0 * h);
                    let dv = (vel(&c) - vel(&a)) / (2.0 * h);
                    let v = b.fingers[f][k].velocity_at(local);
                    let acc = b.fingers[f][k].acceleration_at(local);
                    assert!(
                        (dp - v).length() < 1e-8,
                        "t {t} finger {f} link {k}: {dp} vs {v}"
                    );
                    assert!(
                        (dv - acc).length() < 1e-5 * (1.0 + acc.length()),
                        "t {t} finger {f} link {k}: {dv} vs {acc}"
                    );
                }
            }
        }
    }

    /// The built-in hands: the names the thesis gives, every base on its side of the palm, the
    /// fingers of the row not overlapping at the start, and the thumb closing towards them.
    #[test]
    fn the_builtin_hands_have_their_fingers() {
        for (hand, names) in [
            (
                BuiltinHand::FiveFinger,
                vec!["index", "middle", "ring", "little", "thumb"],
            ),
            (BuiltinHand::Pinch, vec!["index", "middle", "thumb"]),
        ] {
            let fingers = builtin_fingers(hand);
            let got: Vec<&str> = fingers.iter().map(|f| f.name.as_str()).collect();
            assert_eq!(got, names);
            for f in &fingers {
                assert_eq!(f.base[1] > 0.0, f.name != "thumb", "{}", f.name);
                // Every finger closes: its base joint turns towards the palm's middle plane.
                assert!(f.joint_speeds_rad_s[0] * f.base[1] < 0.0, "{}", f.name);
            }
            for (a, b) in fingers.iter().zip(fingers.iter().skip(1)) {
                if a.base[1] == b.base[1] {
                    let apart = (a.base[2] - b.base[2]).abs();
                    assert!(apart > a.thickness, "{} and {}", a.name, b.name);
                }
            }
        }
    }
}

/// One of the hand's solids placed in the tank: a bar or a hinge fillet, within `radius` of
/// `centre`.
#[derive(Debug, Clone)]
struct PlacedSolid {
    centre: Vec3,
    radius: Real,
    finger: Option<usize>,
    link: usize,
    /// A bar's local box (centre, half extents); `None` for the fillet at the link's joint.
    bar: Option<(Vec3, Vec3)>,
}

/// The hand at one instant with each solid's bounding sphere ([`Hand3d::placed`]).
#[derive(Debug, Clone)]
pub struct PlacedHand3d<'a> {
    hand: &'a Hand3d,
    pub state: Hand3dState,
    solids: Vec<PlacedSolid>,
}

impl PlacedHand3d<'_> {
    /// The signed distance from the tank point `p` to the hand, as [`Hand3d::sdf`], and the
    /// velocity there of the link nearest it; solids farther than `band` from `p` by their
    /// bounding spheres are skipped (their distance is then a lower bound: beyond `band`).
    pub fn sample(&self, p: Vec3, band: Real) -> (Real, Vec3) {
        let (mut nearest, mut bound) = ((Real::INFINITY, None), Real::INFINITY);
        for s in &self.solids {
            let lower = (p - s.centre).length() - s.radius;
            if lower > band {
                bound = bound.min(lower);
                continue;
            }
            let link = Hand3d::link_of(&self.state, s.finger, s.link);
            let d = match (s.bar, s.finger) {
                (Some((c, h)), _) => box_sdf(link.pose.to_local(p), c, h),
                (None, Some(k)) => self.hand.fillet_sdf(&self.state, k, s.link, p),
                (None, None) => Real::INFINITY,
            };
            if d < nearest.0 {
                nearest = (d, Some(link));
            }
        }
        let velocity = nearest
            .1
            .map_or(Vec3::ZERO, |l| l.velocity_at(l.pose.to_local(p)));
        (nearest.0.min(bound), velocity)
    }
}
