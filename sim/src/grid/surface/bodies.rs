//! The bodies the surface integral knows: the 2D object and the 3D one.

use super::{Patch, SurfaceBody};
use crate::scene::{Object, Object3d};
use crate::units::{Real, Vec2, Vec3};

impl SurfaceBody<2> for Object {
    fn distance(&self, x: [Real; 2]) -> Real {
        self.sdf(Vec2::from_array(x))
    }
    fn surface_cell(&self, x: [Real; 2]) -> usize {
        self.shape.surface_cell(self.to_local(Vec2::from_array(x)))
    }
    fn surface_cells(&self) -> usize {
        self.shape.cell_count()
    }
    fn centre_of_gravity(&self) -> [Real; 2] {
        self.center_of_gravity().to_array()
    }
    fn size(&self) -> Real {
        self.shape.area().sqrt()
    }
}

/// A 3D object's surface cells are [`crate::shape3d::Shape3d::surface_cell`]'s, `cells_per_edge`
/// along each edge of a box's faces; its centre of gravity is its frame's origin.
impl SurfaceBody<3> for Object3d {
    fn distance(&self, x: [Real; 3]) -> Real {
        self.sdf(Vec3::from_array(x))
    }
    fn surface_cell(&self, x: [Real; 3]) -> usize {
        let local = self.pose.to_local(Vec3::from_array(x));
        self.shape.surface_cell(local, self.cells_per_edge)
    }
    fn surface_cells(&self) -> usize {
        self.shape.surface_cells(self.cells_per_edge)
    }
    fn centre_of_gravity(&self) -> [Real; 3] {
        self.pose.origin.to_array()
    }
    fn size(&self) -> Real {
        2.0 * self.shape.half_extents().max_element()
    }
    /// A box's face is split into `m x m'` patches, `m` a multiple of `cells_per_edge`; a
    /// sphere or a cylinder is one patch.
    fn patch(&self, x: [Real; 3], width: Real) -> Option<Patch<3>> {
        use crate::shape3d::Shape3d;
        use std::f64::consts::PI;
        Some(match self.shape {
            Shape3d::Box { half } => {
                let p = self.pose.to_local(Vec3::from_array(x));
                let n = self.cells_per_edge;
                let reach = |a: usize| p[a].abs() / half[a];
                let a = (0..3).fold(0, |best, a| if reach(a) > reach(best) { a } else { best });
                let side = if p[a] > 0.0 { 1.0 } else { -1.0 };
                let face = 2 * a + usize::from(p[a] > 0.0);
                let (u, v) = match a {
                    0 => (1, 2),
                    1 => (0, 2),
                    _ => (0, 1),
                };
                let split = |b: usize| n * ((2.0 * half[b] / (n as Real * width)).ceil() as usize).max(1);
                let (mu, mv) = (split(u), split(v));
                let index = |b: usize, m: usize| {
                    let t = (p[b] + half[b]) / (2.0 * half[b]);
                    ((t * m as Real).floor().max(0.0) as usize).min(m - 1)
                };
                let (iu, iv) = (index(u, mu), index(v, mv));
                let (wu, wv) = (2.0 * half[u] / mu as Real, 2.0 * half[v] / mv as Real);
                let mut centre = Vec3::ZERO;
                centre[a] = side * half[a];
                centre[u] = -half[u] + (iu as Real + 0.5) * wu;
                centre[v] = -half[v] + (iv as Real + 0.5) * wv;
                let axis = |b: usize| (self.pose.rotation * Vec3::AXES[b]).to_array();
                Patch {
                    // Ids of different faces never meet: a face has far fewer than 2^32 patches.
                    id: (face << 32) + iv * mu + iu,
                    area: wu * wv,
                    flat: Some((self.pose.to_world(centre).to_array(), [axis(u), axis(v)])),
                }
            }
            Shape3d::Sphere { radius } => Patch {
                id: 0,
                area: 4.0 * PI * radius * radius,
                flat: None,
            },
            Shape3d::Cylinder {
                radius,
                half_length,
            } => Patch {
                id: 0,
                area: 2.0 * PI * radius * (2.0 * half_length + radius),
                flat: None,
            },
        })
    }

    /// A box's face normal (the face [`crate::shape3d::Shape3d::surface_cell`] gives the
    /// point), a sphere's radius, a cylinder's side or cap, whichever the point reaches
    /// furthest relative to its size.
    fn normal_at(&self, x: [Real; 3]) -> Option<[Real; 3]> {
        use crate::shape3d::Shape3d;
        let p = self.pose.to_local(Vec3::from_array(x));
        let local = match self.shape {
            Shape3d::Box { half } => {
                let reach = |a: usize| p[a].abs() / half[a];
                let a = (0..3).fold(0, |best, a| if reach(a) > reach(best) { a } else { best });
                Vec3::AXES[a] * if p[a] > 0.0 { 1.0 } else { -1.0 }
            }
            Shape3d::Sphere { .. } => p.normalize_or_zero(),
            Shape3d::Cylinder {
                radius,
                half_length,
            } => {
                if p.z.abs() / half_length > p.truncate().length() / radius {
                    Vec3::Z * p.z.signum()
                } else {
                    p.with_z(0.0).normalize_or_zero()
                }
            }
        };
        Some((self.pose.rotation * local).to_array())
    }
}
