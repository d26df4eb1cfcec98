//! The 3D bodies' shapes as signed distances (negative inside): boxes, spheres and cylinders in
//! their own frames, placed by a rigid pose (issue 34).

use crate::units::{Mat3, Real, Vec3};

/// A rigid pose: `to_world(p) = origin + rotation p`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose3d {
    pub origin: Vec3,
    pub rotation: Mat3,
}

impl Pose3d {
    #[inline]
    pub fn to_world(&self, local: Vec3) -> Vec3 {
        self.origin + self.rotation * local
    }

    /// World point `p` in the frame (the rotation's inverse is its transpose).
    #[inline]
    pub fn to_local(&self, p: Vec3) -> Vec3 {
        self.rotation.transpose() * (p - self.origin)
    }
}

/// Signed distance to the box of half extents `half` about `center` (its own axes).
pub fn box_sdf(p: Vec3, center: Vec3, half: Vec3) -> Real {
    let q = (p - center).abs() - half;
    q.max(Vec3::ZERO).length() + q.max_element().min(0.0)
}

/// A convex shape in its own frame, centred on its origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape3d {
    /// Half extents along x, y, z.
    Box {
        half: Vec3,
    },
    Sphere {
        radius: Real,
    },
    /// Along its own z: `radius` and half the length.
    Cylinder {
        radius: Real,
        half_length: Real,
    },
}

impl Shape3d {
    /// Signed distance from the shape's own-frame point `p`.
    pub fn sdf(&self, p: Vec3) -> Real {
        match *self {
            Shape3d::Box { half } => box_sdf(p, Vec3::ZERO, half),
            Shape3d::Sphere { radius } => p.length() - radius,
            Shape3d::Cylinder {
                radius,
                half_length,
            } => {
                let d = glam::DVec2::new(p.truncate().length() - radius, p.z.abs() - half_length);
                d.max(glam::DVec2::ZERO).length() + d.max_element().min(0.0)
            }
        }
    }

    /// Half extents of the box around the shape in its own frame.
    pub fn half_extents(&self) -> Vec3 {
        match *self {
            Shape3d::Box { half } => half,
            Shape3d::Sphere { radius } => Vec3::splat(radius),
            Shape3d::Cylinder {
                radius,
                half_length,
            } => Vec3::new(radius, radius, half_length),
        }
    }

    /// The corners of that box, in the shape's frame.
    pub fn bounding_corners(&self) -> [Vec3; 8] {
        let h = self.half_extents();
        std::array::from_fn(|k| {
            let s = |bit: usize| if k >> bit & 1 == 1 { 1.0 } else { -1.0 };
            Vec3::new(s(0) * h.x, s(1) * h.y, s(2) * h.z)
        })
    }

    /// The smallest thickness of the shape (m).
    pub fn thinnest(&self) -> Real {
        2.0 * self.half_extents().min_element()
    }

    /// The shape's volume (m^3).
    pub fn volume(&self) -> Real {
        match *self {
            Shape3d::Box { half } => 8.0 * half.x * half.y * half.z,
            Shape3d::Sphere { radius } => 4.0 / 3.0 * std::f64::consts::PI * radius.powi(3),
            Shape3d::Cylinder {
                radius,
                half_length,
            } => std::f64::consts::PI * radius * radius * 2.0 * half_length,
        }
    }

    /// The principal moments of inertia about the centre, along the shape's own axes, per unit
    /// density (m^5): a box of edges `a, b, c` has `V (b^2 + c^2) / 12` about x; a sphere
    /// `2 V r^2 / 5`; a cylinder of length `L` `V r^2 / 2` about its axis and
    /// `V (r^2 / 4 + L^2 / 12)` across it.
    pub fn unit_inertia(&self) -> Vec3 {
        let v = self.volume();
        match *self {
            Shape3d::Box { half } => {
                let e2 = (2.0 * half) * (2.0 * half);
                Vec3::new(e2.y + e2.z, e2.x + e2.z, e2.x + e2.y) * (v / 12.0)
            }
            Shape3d::Sphere { radius } => Vec3::splat(0.4 * v * radius * radius),
            Shape3d::Cylinder {
                radius,
                half_length,
            } => {
                let across = v * (radius * radius / 4.0 + half_length * half_length / 3.0);
                Vec3::new(across, across, 0.5 * v * radius * radius)
            }
        }
    }

    /// How far the shape reaches from its centre along the unit direction `u` of its own frame
    /// (its support function): exact for all three shapes, so a turned body's extent along a
    /// wall's normal is known without sampling its surface.
    pub fn reach_along(&self, u: Vec3) -> Real {
        match *self {
            Shape3d::Box { half } => (u.abs() * half).element_sum(),
            Shape3d::Sphere { radius } => radius * u.length(),
            Shape3d::Cylinder {
                radius,
                half_length,
            } => radius * u.truncate().length() + half_length * u.z.abs(),
        }
    }

    /// How many surface cells the shape's surface is split into, `n` along each edge of each
    /// face of a box (`6 n^2`); a sphere or a cylinder is one cell.
    pub fn surface_cells(&self, n: usize) -> usize {
        match self {
            Shape3d::Box { .. } => 6 * n * n,
            Shape3d::Sphere { .. } | Shape3d::Cylinder { .. } => 1,
        }
    }

    /// The surface cell of the own-frame point `p` (on or near the surface), the 3D form of
    /// thesis table 4.1's numbering. A box's faces come in the order -x, +x, -y, +y, -z, +z
    /// (face `2 a + side`); on the face normal to axis `a` the other two axes, `u < v`, split
    /// it into `n x n` cells, numbered `n * row + column` with the column along `u` and the row
    /// along `v`, each from its negative end. A point belongs to the face whose axis its own
    /// coordinates reach furthest along, relative to the half extent (the first such axis at a
    /// tie, so an edge or corner goes to the lower axis's face).
    pub fn surface_cell(&self, p: Vec3, n: usize) -> usize {
        let Shape3d::Box { half } = *self else {
            return 0;
        };
        let reach = |a: usize| p[a].abs() / half[a];
        let a = (0..3).fold(0, |best, a| if reach(a) > reach(best) { a } else { best });
        let side = usize::from(p[a] > 0.0);
        let (u, v) = match a {
            0 => (1, 2),
            1 => (0, 2),
            _ => (0, 1),
        };
        let along = |b: usize| {
            let t = (p[b] + half[b]) / (2.0 * half[b]);
            ((t * n as Real).floor().max(0.0) as usize).min(n - 1)
        };
        (2 * a + side) * n * n + n * along(v) + along(u)
    }
}

/// Points on the surface of the box of half extents `half` about `center`, about `step` apart
/// (every face's grid of points, edges included), for measuring gaps.
pub fn box_surface_points(center: Vec3, half: Vec3, step: Real) -> Vec<Vec3> {
    let mut out = Vec::new();
    for axis in 0..3 {
        let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
        let count = |a: usize| ((2.0 * half[a] / step).ceil() as usize).max(1);
        let (nu, nv) = (count(u), count(v));
        for side in [-1.0, 1.0] {
            for a in 0..=nu {
                for b in 0..=nv {
                    let mut p = Vec3::ZERO;
                    p[axis] = side * half[axis];
                    p[u] = -half[u] + 2.0 * half[u] * a as Real / nu as Real;
                    p[v] = -half[v] + 2.0 * half[v] * b as Real / nv as Real;
                    out.push(center + p);
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::rotation_rpy;

    /// Every cell of a box's surface is some face point's, in the documented order, and the
    /// mirror image of a point across a face's mid-plane lands in the mirrored cell.
    #[test]
    fn a_boxs_surface_cells_follow_the_documented_order() {
        let (half, n) = (Vec3::new(0.1, 0.2, 0.3), 4);
        let b = Shape3d::Box { half };
        assert_eq!(b.surface_cells(n), 96);
        let mut hit = vec![0; 96];
        for p in box_surface_points(Vec3::ZERO, half, 0.01) {
            // Off the edges, where the order's tie rule decides.
            let inside = (0..3).filter(|a| p[*a].abs() < half[*a] - 1e-9).count();
            if inside == 2 {
                hit[b.surface_cell(p, n)] += 1;
            }
        }
        assert!(hit.iter().all(|h| *h > 0), "{hit:?}");
        // The +y face is face 3; on it u = x, v = z. A point near (-x, +y, +z) is in its row
        // n - 1, column 0; the -x face's (face 0; u = y, v = z) first cell is at (-y, -z).
        let c = b.surface_cell(Vec3::new(-0.09, 0.2, 0.29), n);
        assert_eq!(c, 3 * 16 + 4 * 3);
        assert_eq!(b.surface_cell(Vec3::new(-0.1, -0.19, -0.29), n), 0);
        // Mirroring z on the +x face mirrors the row.
        let (p, q) = (Vec3::new(0.1, 0.05, 0.21), Vec3::new(0.1, 0.05, -0.21));
        let (cp, cq) = (b.surface_cell(p, n) - 16, b.surface_cell(q, n) - 16);
        assert_eq!((cp % 4, cp / 4), (cq % 4, 3 - cq / 4));
        assert_eq!(Shape3d::Sphere { radius: 0.1 }.surface_cell(Vec3::X, n), 0);
    }

    #[test]
    fn distances_are_exact_on_the_axes_and_zero_on_the_surface() {
        let b = Shape3d::Box {
            half: Vec3::new(0.1, 0.2, 0.3),
        };
        assert!((b.sdf(Vec3::new(0.3, 0.0, 0.0)) - 0.2).abs() < 1e-15);
        assert!((b.sdf(Vec3::ZERO) + 0.1).abs() < 1e-15);
        // Outside a corner: the distance to the corner.
        let c = Vec3::new(0.1, 0.2, 0.3);
        assert!((b.sdf(c + Vec3::splat(0.01)) - 0.01 * 3f64.sqrt()).abs() < 1e-12);
        let s = Shape3d::Sphere { radius: 0.1 };
        assert!((s.sdf(Vec3::new(0.0, 0.3, 0.0)) - 0.2).abs() < 1e-15);
        let cy = Shape3d::Cylinder {
            radius: 0.1,
            half_length: 0.2,
        };
        assert!((cy.sdf(Vec3::new(0.0, 0.0, 0.25)) - 0.05).abs() < 1e-15);
        assert!((cy.sdf(Vec3::new(0.15, 0.0, 0.0)) - 0.05).abs() < 1e-15);
        assert!((cy.sdf(Vec3::ZERO) + 0.1).abs() < 1e-15);
        for p in box_surface_points(Vec3::ZERO, Vec3::new(0.1, 0.2, 0.3), 0.02) {
            assert!(b.sdf(p).abs() < 1e-12, "{p}");
        }
    }

    /// Volumes and inertias against the textbook formulas, and each shape's reach along a
    /// direction against the farthest of many surface points.
    #[test]
    fn volumes_inertias_and_reaches_are_the_textbook_ones() {
        let pi = std::f64::consts::PI;
        let b = Shape3d::Box {
            half: Vec3::new(0.1, 0.2, 0.3),
        };
        assert!((b.volume() - 0.048).abs() < 1e-15);
        // m (b^2 + c^2) / 12 with edges 0.2, 0.4, 0.6.
        let i = b.unit_inertia();
        assert!((i.x - 0.048 * (0.16 + 0.36) / 12.0).abs() < 1e-15, "{i}");
        assert!((i.z - 0.048 * (0.04 + 0.16) / 12.0).abs() < 1e-15, "{i}");
        let s = Shape3d::Sphere { radius: 0.1 };
        assert!((s.volume() - 4.0 / 3.0 * pi * 1e-3).abs() < 1e-15);
        assert!((s.unit_inertia().y - 0.4 * s.volume() * 0.01).abs() < 1e-15);
        let c = Shape3d::Cylinder {
            radius: 0.1,
            half_length: 0.2,
        };
        assert!((c.volume() - pi * 0.01 * 0.4).abs() < 1e-15);
        let ic = c.unit_inertia();
        assert!((ic.z - 0.5 * c.volume() * 0.01).abs() < 1e-15);
        assert!((ic.x - c.volume() * (0.01 / 4.0 + 0.16 / 12.0)).abs() < 1e-15);
        // The farthest points along u: a box's are among its corners, a cylinder's on its
        // rims, a sphere's at r u; every such point lies on the surface.
        let u = rotation_rpy([0.4, -0.9, 2.1]) * Vec3::X;
        let corners = b.bounding_corners();
        let rims: Vec<Vec3> = (0..3600)
            .flat_map(|k| {
                let a = k as Real * pi / 1800.0;
                [-0.2, 0.2].map(|z| Vec3::new(0.1 * a.cos(), 0.1 * a.sin(), z))
            })
            .collect();
        let on_sphere = [u * 0.1];
        for (shape, points) in [(b, &corners[..]), (c, &rims[..]), (s, &on_sphere[..])] {
            assert!(
                points.iter().all(|p| shape.sdf(*p).abs() < 1e-12),
                "{shape:?}"
            );
            let farthest = points.iter().map(|p| p.dot(u)).fold(Real::MIN, Real::max);
            let reach = shape.reach_along(u);
            assert!(
                farthest <= reach + 1e-12 && farthest > reach - 1e-5,
                "{shape:?}: {farthest} against {reach}"
            );
        }
    }

    #[test]
    fn a_pose_maps_there_and_back_and_rpy_turns_about_fixed_axes() {
        let pose = Pose3d {
            origin: Vec3::new(0.1, 0.2, 0.3),
            rotation: rotation_rpy([0.3, -0.7, 1.9]),
        };
        let p = Vec3::new(-0.4, 0.5, 0.25);
        assert!((pose.to_world(pose.to_local(p)) - p).length() < 1e-15);
        // A yaw of 90 degrees turns x into y; a pitch of 90 degrees turns x into -z.
        let yaw = rotation_rpy([0.0, 0.0, std::f64::consts::FRAC_PI_2]);
        assert!((yaw * Vec3::X - Vec3::Y).length() < 1e-15);
        let pitch = rotation_rpy([0.0, std::f64::consts::FRAC_PI_2, 0.0]);
        assert!((pitch * Vec3::X + Vec3::Z).length() < 1e-15);
    }
}
