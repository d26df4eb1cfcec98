//! A 3D scene's bodies as ParaView surfaces (legacy VTK polydata): the object and every bar of
//! the hand at one instant of its prescribed motion, each polygon tagged with its body (0 the
//! object, 1 the palm, 2 + k finger k), so that a scene's preshape and its closing can be looked
//! at before any flow is simulated (issue 34).

use crate::scene::Scene3d;
use crate::shape3d::{Pose3d, Shape3d};
use crate::units::{Real, Vec3};
use serde::{Deserialize, Serialize};
use std::io::Write;

/// Facets of the round shapes: around and (for a sphere) from pole to pole.
const AROUND: usize = 32;
const POLE_TO_POLE: usize = 16;

/// Polygons as point lists, each with its body tag.
#[derive(Default)]
struct Surfaces {
    points: Vec<Vec3>,
    polygons: Vec<(Vec<usize>, u32)>,
}

impl Surfaces {
    fn add(&mut self, corners: &[Vec3], body: u32) {
        let first = self.points.len();
        self.points.extend_from_slice(corners);
        self.polygons
            .push(((first..first + corners.len()).collect(), body));
    }

    /// The six faces of the box of half extents `h` about `c`, placed by `to_world`.
    fn add_box(&mut self, c: Vec3, h: Vec3, to_world: impl Fn(Vec3) -> Vec3, body: u32) {
        let corner =
            |sx: Real, sy: Real, sz: Real| to_world(c + Vec3::new(sx * h.x, sy * h.y, sz * h.z));
        for axis in 0..3 {
            for side in [-1.0, 1.0] {
                // The face normal to `axis` at `side`, its corners counter-clockwise seen from
                // outside.
                let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
                let at = |a: Real, b: Real| {
                    let mut s = [0.0; 3];
                    s[axis] = side;
                    s[u] = a;
                    s[v] = b * side;
                    corner(s[0], s[1], s[2])
                };
                self.add(
                    &[at(-1.0, -1.0), at(1.0, -1.0), at(1.0, 1.0), at(-1.0, 1.0)],
                    body,
                );
            }
        }
    }

    fn add_shape(&mut self, shape: &Shape3d, pose: &Pose3d, body: u32) {
        let to_world = |p: Vec3| pose.to_world(p);
        match *shape {
            Shape3d::Box { half } => self.add_box(Vec3::ZERO, half, to_world, body),
            Shape3d::Sphere { radius } => {
                let at = |i: usize, j: usize| {
                    let (phi, theta) = (
                        std::f64::consts::TAU * i as Real / AROUND as Real,
                        std::f64::consts::PI * j as Real / POLE_TO_POLE as Real,
                    );
                    to_world(
                        radius
                            * Vec3::new(
                                theta.sin() * phi.cos(),
                                theta.sin() * phi.sin(),
                                theta.cos(),
                            ),
                    )
                };
                for j in 0..POLE_TO_POLE {
                    for i in 0..AROUND {
                        self.add(
                            &[at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)],
                            body,
                        );
                    }
                }
            }
            Shape3d::Cylinder {
                radius,
                half_length,
            } => {
                let rim = |i: usize, z: Real| {
                    let phi = std::f64::consts::TAU * i as Real / AROUND as Real;
                    to_world(Vec3::new(radius * phi.cos(), radius * phi.sin(), z))
                };
                for i in 0..AROUND {
                    let (a, b) = (rim(i, -half_length), rim(i + 1, -half_length));
                    let (c, d) = (rim(i + 1, half_length), rim(i, half_length));
                    self.add(&[a, b, c, d], body);
                }
                let top: Vec<Vec3> = (0..AROUND).map(|i| rim(i, half_length)).collect();
                let bottom: Vec<Vec3> = (0..AROUND).rev().map(|i| rim(i, -half_length)).collect();
                self.add(&top, body);
                self.add(&bottom, body);
            }
        }
    }
}

/// The bodies of `scene` at time `t`, polygon by polygon.
fn surfaces_of(scene: &Scene3d, t: Real) -> Surfaces {
    let mut s = Surfaces::default();
    if let Some(o) = &scene.object {
        s.add_shape(&o.shape, &o.pose, 0);
    }
    if let Some(hand) = &scene.hand {
        let state = hand.state_at(t);
        for (finger, link, c, h) in hand.bars() {
            let (l, body) = match finger {
                None => (state.palm, 1),
                Some(k) => (state.fingers[k][link], 2 + k as u32),
            };
            s.add_box(c, h, |p| l.position(p), body);
        }
    }
    s
}

/// A 3D scene's bodies at one instant as faces to draw (m, tank frame): what `/v1/outline`
/// answers for a 3D scene (since 0.4.11), the same polygons as the ParaView file's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct SceneOutline3d {
    pub dimension: u8,
    /// The tank's width, height and depth (x, y, z; y up).
    pub tank: [Real; 3],
    /// Every face: its corners in order and its body (0 the object, 1 the palm, 2 + k finger k).
    pub faces: Vec<Face3d>,
    /// The object's centre of gravity.
    pub object_cog: Option<[Real; 3]>,
    /// The fingertips, finger by finger.
    pub tips: Vec<[Real; 3]>,
    /// The finger names, in the order of the bodies 2, 3, ..
    pub fingers: Vec<String>,
    pub time_s: Real,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Face3d {
    pub body: u32,
    pub points: Vec<[Real; 3]>,
}

/// The outline of `scene` with the hand at time `t` of its prescribed motion.
pub fn scene_outline_3d(scene: &Scene3d, t: Real) -> SceneOutline3d {
    let s = surfaces_of(scene, t);
    let faces = s
        .polygons
        .iter()
        .map(|(ids, body)| Face3d {
            body: *body,
            points: ids.iter().map(|k| s.points[*k].to_array()).collect(),
        })
        .collect();
    SceneOutline3d {
        dimension: 3,
        tank: scene.tank.to_array(),
        faces,
        object_cog: scene.object.as_ref().map(|o| o.pose.origin.to_array()),
        tips: scene
            .hand
            .as_ref()
            .map(|h| h.tips_at(t).iter().map(|p| p.to_array()).collect())
            .unwrap_or_default(),
        fingers: scene
            .hand
            .as_ref()
            .map(|h| h.fingers.iter().map(|f| f.name.clone()).collect())
            .unwrap_or_default(),
        time_s: t,
    }
}

/// Writes the bodies of `scene` at time `t` as one legacy VTK polydata file.
pub fn write_vtk(w: &mut dyn Write, scene: &Scene3d, t: Real) -> std::io::Result<()> {
    let s = surfaces_of(scene, t);
    writeln!(w, "# vtk DataFile Version 3.0")?;
    writeln!(w, "preshape 3D scene bodies at t = {t} s")?;
    writeln!(w, "ASCII\nDATASET POLYDATA")?;
    writeln!(w, "POINTS {} double", s.points.len())?;
    for p in &s.points {
        writeln!(w, "{} {} {}", p.x, p.y, p.z)?;
    }
    let size: usize = s.polygons.iter().map(|(p, _)| p.len() + 1).sum();
    writeln!(w, "POLYGONS {} {size}", s.polygons.len())?;
    for (p, _) in &s.polygons {
        let ids: Vec<String> = p.iter().map(|k| k.to_string()).collect();
        writeln!(w, "{} {}", p.len(), ids.join(" "))?;
    }
    writeln!(w, "CELL_DATA {}", s.polygons.len())?;
    writeln!(w, "SCALARS body int 1\nLOOKUP_TABLE default")?;
    for (_, body) in &s.polygons {
        writeln!(w, "{body}")?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The outline holds the same faces as the ParaView file (the cube's six, six per bar),
    /// each tagged with its body, the tips one per finger, every corner inside the tank.
    #[test]
    fn the_outline_is_the_paraview_files_faces() {
        let path = format!(
            "{}/../examples/scenes/cube_five_finger_3d.json",
            env!("CARGO_MANIFEST_DIR")
        );
        let spec = crate::scene::parse_spec3d(&std::fs::read_to_string(path).expect("example"))
            .expect("parses");
        let scene = Scene3d::check(&spec).expect("checks");
        let o = scene_outline_3d(&scene, 0.0);
        assert_eq!(o.fingers.len(), 5);
        assert_eq!(o.tips.len(), 5);
        assert_eq!(o.faces.len(), 6 * (1 + 1 + 2 * 5));
        for body in 0..(2 + 5) {
            assert_eq!(
                o.faces.iter().filter(|f| f.body == body).count(),
                6 * if body < 2 { 1 } else { 2 }
            );
        }
        let tank = o.tank;
        assert!(o
            .faces
            .iter()
            .flat_map(|f| &f.points)
            .all(|p| (0..3).all(|k| p[k] > 0.0 && p[k] < tank[k])));
        let mut vtk = Vec::new();
        write_vtk(&mut vtk, &scene, 0.0).expect("writes");
        let text = String::from_utf8(vtk).expect("ascii");
        assert!(text.contains(&format!("POLYGONS {} ", o.faces.len())));
    }

    /// The pinch over the cube: one polygon per face of the cube and of each of the palm's and
    /// the fingers' bars (6 x (1 + 1 + 2 x 3)), the counts the header states, every point of the
    /// hand on the hand (on its bars' surfaces, or inside a neighbouring bar where two meet)
    /// and every point of the cube on the cube.
    #[test]
    fn the_pinch_over_the_cube_is_written_face_by_face() {
        let path = format!(
            "{}/../examples/scenes/cube_pinch_3d.json",
            env!("CARGO_MANIFEST_DIR")
        );
        let spec = crate::scene::parse_spec3d(&std::fs::read_to_string(path).expect("example"))
            .expect("parses");
        let scene = Scene3d::check(&spec).expect("checks");
        let mut out = Vec::new();
        write_vtk(&mut out, &scene, 0.1).expect("writes");
        let text = String::from_utf8(out).expect("ascii");
        let count = |key: &str| -> usize {
            let line = text.lines().find(|l| l.starts_with(key)).expect(key);
            line.split_whitespace()
                .nth(1)
                .expect("count")
                .parse()
                .expect("number")
        };
        assert_eq!(count("POLYGONS"), 6 * 8);
        assert_eq!(count("POINTS"), 6 * 8 * 4);
        assert_eq!(count("CELL_DATA"), 6 * 8);
        let hand = scene.hand.as_ref().expect("hand");
        let state = hand.state_at(0.1);
        let points: Vec<Vec3> = text
            .lines()
            .skip_while(|l| !l.starts_with("POINTS"))
            .skip(1)
            .take(count("POINTS"))
            .map(|l| {
                let v: Vec<Real> = l.split(' ').map(|x| x.parse().expect("number")).collect();
                Vec3::new(v[0], v[1], v[2])
            })
            .collect();
        let object = scene.object.as_ref().expect("object");
        for p in &points[..24] {
            assert!(object.sdf(*p).abs() < 1e-12, "{p}");
        }
        for p in &points[24..] {
            assert!(hand.sdf(&state, *p) < 1e-12, "{p}");
        }
        assert!(points[24..]
            .iter()
            .any(|p| hand.sdf(&state, *p).abs() < 1e-12));
    }
}
