//! Body outlines in their own frame: signed distance, area centroid, surface cells, and the
//! particle lattices that turn an outline into "solidified fluid" (thesis section 6.3.1).

use crate::units::{cross, Real, Vec2};
use std::f64::consts::PI;

/// A closed outline in a body frame. Negative signed distance is inside.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// A counter-clockwise polygon, `cells_per_edge` surface cells on each edge. A rectangle is a
    /// polygon whose vertices start at its top-left corner, so that edges run left face, bottom,
    /// right, top: the order of thesis table 4.1.
    Polygon {
        vertices: Vec<Vec2>,
        cells_per_edge: usize,
        /// `Some((width, height))` when the polygon is an axis-aligned rectangle centred on the
        /// origin; its particles then sit on an exactly aligned lattice.
        rectangle: Option<(Real, Real)>,
    },
    /// A circle centred on the origin with `cells` equal sectors counter-clockwise from +x.
    Circle { radius: Real, cells: usize },
}

/// A point on a body's outline where the surface pressure is measured (thesis eq. 4.8).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfacePoint {
    /// Body-frame position on the outline.
    pub local: Vec2,
    /// Outward unit normal in the body frame.
    pub normal: Vec2,
    /// Length of outline the point stands for (m).
    pub length: Real,
    pub cell: usize,
}

/// A sampled particle of a body: its position in the body frame and the area it stands for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    pub local: Vec2,
    pub volume: Real,
}

impl Shape {
    /// An axis-aligned rectangle centred on the origin.
    pub fn rectangle(width: Real, height: Real, cells_per_face: usize) -> Self {
        let (a, b) = (0.5 * width, 0.5 * height);
        Shape::Polygon {
            vertices: vec![
                Vec2::new(-a, b),
                Vec2::new(-a, -b),
                Vec2::new(a, -b),
                Vec2::new(a, b),
            ],
            cells_per_edge: cells_per_face,
            rectangle: Some((width, height)),
        }
    }

    /// Signed distance from `p` (body frame) to the outline (m), negative inside.
    pub fn sdf(&self, p: Vec2) -> Real {
        match self {
            Shape::Circle { radius, .. } => p.length() - radius,
            Shape::Polygon { vertices, .. } => {
                let d = polygon_edges(vertices)
                    .map(|(a, b)| segment_distance(p, a, b))
                    .fold(Real::INFINITY, Real::min);
                if point_in_polygon(p, vertices) {
                    -d
                } else {
                    d
                }
            }
        }
    }

    /// The radius of the smallest disc about the body-frame origin holding the outline.
    pub fn bounding_radius(&self) -> Real {
        match self {
            Shape::Circle { radius, .. } => *radius,
            Shape::Polygon { vertices, .. } => {
                vertices.iter().map(|v| v.length()).fold(0.0, Real::max)
            }
        }
    }

    /// Area (m^2 per metre of depth).
    pub fn area(&self) -> Real {
        match self {
            Shape::Circle { radius, .. } => PI * radius * radius,
            Shape::Polygon { vertices, .. } => signed_area(vertices),
        }
    }

    /// Area centroid, the centre of gravity of a uniform body (body frame).
    pub fn centroid(&self) -> Vec2 {
        match self {
            Shape::Circle { .. } => Vec2::ZERO,
            Shape::Polygon { vertices, .. } => {
                let a = signed_area(vertices);
                let mut c = Vec2::ZERO;
                for (p, q) in polygon_edges(vertices) {
                    c += (p + q) * cross(p, q);
                }
                c / (6.0 * a)
            }
        }
    }

    /// Second moment of area about the centroid, `int |r - c|^2 dA` (m^4 per metre).
    pub fn polar_moment(&self) -> Real {
        match self {
            Shape::Circle { radius, .. } => 0.5 * PI * radius.powi(4),
            Shape::Polygon { vertices, .. } => {
                let c = self.centroid();
                let mut j = 0.0;
                for (p, q) in polygon_edges(vertices) {
                    let (p, q) = (p - c, q - c);
                    j += cross(p, q) * (p.dot(p) + p.dot(q) + q.dot(q));
                }
                j / 12.0
            }
        }
    }

    /// Number of surface cells.
    pub fn cell_count(&self) -> usize {
        match self {
            Shape::Circle { cells, .. } => *cells,
            Shape::Polygon {
                vertices,
                cells_per_edge,
                ..
            } => vertices.len() * cells_per_edge,
        }
    }

    /// The surface cell nearest to `p` (body frame): the cell of the closest outline point.
    pub fn surface_cell(&self, p: Vec2) -> usize {
        match self {
            Shape::Circle { cells, .. } => {
                let a = p.y.atan2(p.x).rem_euclid(2.0 * PI);
                ((a / (2.0 * PI) * *cells as Real) as usize).min(cells - 1)
            }
            Shape::Polygon {
                vertices,
                cells_per_edge,
                ..
            } => {
                let mut best = (Real::INFINITY, 0usize, 0.0);
                for (k, (a, b)) in polygon_edges(vertices).enumerate() {
                    let (d, t) = segment_distance_param(p, a, b);
                    // A strict comparison keeps the first edge at exact ties (corners).
                    if d < best.0 - 1e-12 {
                        best = (d, k, t);
                    }
                }
                let n = *cells_per_edge;
                best.1 * n + ((best.2 * n as Real) as usize).min(n - 1)
            }
        }
    }

    /// Points along the outline about `step` apart, each cell split evenly, in cell order.
    pub fn surface_points(&self, step: Real) -> Vec<SurfacePoint> {
        let mut out = Vec::new();
        match self {
            Shape::Circle { radius, cells } => {
                let arc = 2.0 * PI * radius / *cells as Real;
                let m = ((arc / step).ceil() as usize).max(1);
                for c in 0..*cells {
                    for k in 0..m {
                        let a =
                            2.0 * PI * (c as Real + (k as Real + 0.5) / m as Real) / *cells as Real;
                        let n = Vec2::new(a.cos(), a.sin());
                        out.push(SurfacePoint {
                            local: n * *radius,
                            normal: n,
                            length: arc / m as Real,
                            cell: c,
                        });
                    }
                }
            }
            Shape::Polygon {
                vertices,
                cells_per_edge,
                ..
            } => {
                for (e, (a, b)) in polygon_edges(vertices).enumerate() {
                    let edge = b - a;
                    // Counter-clockwise outline: the outward normal is the edge turned clockwise.
                    let normal = Vec2::new(edge.y, -edge.x).normalize_or_zero();
                    let cell_len = edge.length() / *cells_per_edge as Real;
                    let m = ((cell_len / step).ceil() as usize).max(1);
                    for c in 0..*cells_per_edge {
                        for k in 0..m {
                            let s = (c as Real + (k as Real + 0.5) / m as Real)
                                / *cells_per_edge as Real;
                            out.push(SurfacePoint {
                                local: a + edge * s,
                                normal,
                                length: cell_len / m as Real,
                                cell: e * cells_per_edge + c,
                            });
                        }
                    }
                }
            }
        }
        out
    }

    /// The smallest width of the outline (m): what the resolution must be able to represent.
    pub fn thinnest_dimension(&self) -> Real {
        match self {
            Shape::Circle { radius, .. } => 2.0 * radius,
            Shape::Polygon {
                rectangle: Some((w, h)),
                ..
            } => w.min(*h),
            Shape::Polygon { vertices, .. } => {
                // The smallest over edges of the polygon's extent normal to that edge.
                polygon_edges(vertices)
                    .map(|(a, b)| {
                        let n = (b - a).perp().normalize_or_zero();
                        let (lo, hi) = vertices.iter().fold((Real::MAX, Real::MIN), |acc, v| {
                            let s = (*v - a).dot(n);
                            (acc.0.min(s), acc.1.max(s))
                        });
                        hi - lo
                    })
                    .fold(Real::INFINITY, Real::min)
            }
        }
    }

    /// Particles filling the body to `depth` below its outline at spacing about `dx`.
    /// Only a shell as deep as the kernel support is needed for the fluid to see a full
    /// neighbourhood; deeper particles would cost time and change nothing.
    pub fn sample(&self, dx: Real, depth: Real) -> Vec<Sample> {
        match self {
            Shape::Circle { radius, .. } => sample_disc(Vec2::ZERO, *radius, dx, depth),
            Shape::Polygon {
                rectangle: Some((w, h)),
                ..
            } => lattice_box(Vec2::ZERO, Vec2::new(0.5 * w, 0.5 * h), dx)
                .into_iter()
                .filter(|s| self.sdf(s.local) >= -depth)
                .collect(),
            Shape::Polygon { vertices, .. } => {
                let (lo, hi) = bounds(vertices);
                let nx = ((hi.x - lo.x) / dx).ceil() as i64;
                let ny = ((hi.y - lo.y) / dx).ceil() as i64;
                let mut out = Vec::new();
                for j in 0..ny {
                    for i in 0..nx {
                        let p = lo + Vec2::new((i as Real + 0.5) * dx, (j as Real + 0.5) * dx);
                        let d = self.sdf(p);
                        if d < 0.0 && d >= -depth {
                            out.push(Sample {
                                local: p,
                                volume: dx * dx,
                            });
                        }
                    }
                }
                out
            }
        }
    }
}

/// A lattice exactly filling the box `center +- half` with about `dx` spacing: `round(2 half /
/// dx)` (at least one) particles per axis, each standing for its share of the box's area.
pub fn lattice_box(center: Vec2, half: Vec2, dx: Real) -> Vec<Sample> {
    let (nx, ny) = lattice_counts(half, dx);
    let Vec2 { x: sx, y: sy } = lattice_cell(half, dx);
    let mut out = Vec::with_capacity(nx * ny);
    for j in 0..ny {
        for i in 0..nx {
            out.push(Sample {
                local: center - half + Vec2::new((i as Real + 0.5) * sx, (j as Real + 0.5) * sy),
                volume: sx * sy,
            });
        }
    }
    out
}

/// Particles per axis of [`lattice_box`]: `round(2 half / dx)`, at least one.
fn lattice_counts(half: Vec2, dx: Real) -> (usize, usize) {
    let n = |h: Real| ((2.0 * h / dx).round() as usize).max(1);
    (n(half.x), n(half.y))
}

/// The cell each particle of [`lattice_box`] stands for: the box divided by the counts.
pub fn lattice_cell(half: Vec2, dx: Real) -> Vec2 {
    let (nx, ny) = lattice_counts(half, dx);
    Vec2::new(2.0 * half.x / nx as Real, 2.0 * half.y / ny as Real)
}

/// Concentric rings filling a disc to `depth` below its rim; an even count per ring keeps the
/// sampling mirror-symmetric about both axes.
pub fn sample_disc(center: Vec2, radius: Real, dx: Real, depth: Real) -> Vec<Sample> {
    let layers = ((radius / dx).round() as usize).max(1);
    let dr = radius / layers as Real;
    let mut out = Vec::new();
    for k in 0..layers {
        let r = radius - (k as Real + 0.5) * dr;
        if radius - r > depth + 0.5 * dr {
            break;
        }
        let ring_area = 2.0 * PI * r * dr;
        let n = ((2.0 * PI * r / dx / 2.0).round() as usize * 2).max(2);
        if r < 0.25 * dr || n < 3 {
            // The innermost ring collapses to the centre.
            out.push(Sample {
                local: center,
                volume: PI * (radius - k as Real * dr).powi(2),
            });
            break;
        }
        for j in 0..n {
            let a = 2.0 * PI * j as Real / n as Real;
            out.push(Sample {
                local: center + Vec2::new(a.cos(), a.sin()) * r,
                volume: ring_area / n as Real,
            });
        }
    }
    out
}

/// Signed area of a polygon (positive when counter-clockwise).
pub fn signed_area(vertices: &[Vec2]) -> Real {
    0.5 * polygon_edges(vertices)
        .map(|(a, b)| cross(a, b))
        .sum::<Real>()
}

/// Whether a polygon's edges cross each other (it is not simple).
pub fn self_intersects(vertices: &[Vec2]) -> bool {
    let n = vertices.len();
    let edges: Vec<(Vec2, Vec2)> = polygon_edges(vertices).collect();
    for i in 0..n {
        for j in (i + 1)..n {
            if j == i + 1 || (i == 0 && j == n - 1) {
                continue; // neighbours share a vertex
            }
            if segments_cross(edges[i].0, edges[i].1, edges[j].0, edges[j].1) {
                return true;
            }
        }
    }
    false
}

fn polygon_edges(v: &[Vec2]) -> impl Iterator<Item = (Vec2, Vec2)> + '_ {
    (0..v.len()).map(move |i| (v[i], v[(i + 1) % v.len()]))
}

fn bounds(v: &[Vec2]) -> (Vec2, Vec2) {
    v.iter().fold(
        (Vec2::splat(Real::MAX), Vec2::splat(Real::MIN)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    )
}

fn segment_distance(p: Vec2, a: Vec2, b: Vec2) -> Real {
    segment_distance_param(p, a, b).0
}

/// Distance from `p` to segment `ab` and the parameter in [0, 1] of the closest point.
fn segment_distance_param(p: Vec2, a: Vec2, b: Vec2) -> (Real, Real) {
    let ab = b - a;
    let len2 = ab.length_squared();
    let t = if len2 > 0.0 {
        ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    ((p - (a + ab * t)).length(), t)
}

fn point_in_polygon(p: Vec2, v: &[Vec2]) -> bool {
    let mut inside = false;
    for (a, b) in polygon_edges(v) {
        if (a.y > p.y) != (b.y > p.y) {
            let x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
            if p.x < x {
                inside = !inside;
            }
        }
    }
    inside
}

fn segments_cross(a: Vec2, b: Vec2, c: Vec2, d: Vec2) -> bool {
    let d1 = cross(b - a, c - a);
    let d2 = cross(b - a, d - a);
    let d3 = cross(d - c, a - c);
    let d4 = cross(d - c, b - c);
    (d1 * d2 < 0.0) && (d3 * d4 < 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rectangle_cells_follow_table_4_1() {
        let s = Shape::rectangle(0.2, 0.2, 4);
        assert_eq!(s.cell_count(), 16);
        // Left face, top to bottom.
        assert_eq!(s.surface_cell(Vec2::new(-0.09, 0.09)), 0);
        assert_eq!(s.surface_cell(Vec2::new(-0.09, -0.09)), 3);
        // Bottom, left to right.
        assert_eq!(s.surface_cell(Vec2::new(-0.06, -0.099)), 4);
        assert_eq!(s.surface_cell(Vec2::new(0.09, -0.099)), 7);
        // Right, bottom to top; top, right to left.
        assert_eq!(s.surface_cell(Vec2::new(0.099, -0.09)), 8);
        assert_eq!(s.surface_cell(Vec2::new(0.099, 0.06)), 11);
        assert_eq!(s.surface_cell(Vec2::new(0.09, 0.099)), 12);
        assert_eq!(s.surface_cell(Vec2::new(-0.09, 0.099)), 15);
    }

    /// The outline points close the surface: lengths add up to the perimeter and the normals
    /// integrate to zero (a uniform pressure pushes a closed body nowhere).
    #[test]
    fn surface_points_close_the_outline() {
        for s in [
            Shape::rectangle(0.2, 0.1, 4),
            Shape::Circle {
                radius: 0.1,
                cells: 16,
            },
        ] {
            let pts = s.surface_points(0.004);
            let perimeter: Real = pts.iter().map(|p| p.length).sum();
            let net = pts.iter().fold(Vec2::ZERO, |a, p| a + p.normal * p.length);
            assert!(net.length() < 1e-9, "{net}");
            let expect = match &s {
                Shape::Circle { radius, .. } => 2.0 * PI * radius,
                _ => 0.6,
            };
            assert!((perimeter - expect).abs() < 1e-9 * expect);
            for p in &pts {
                assert!(s.sdf(p.local).abs() < 1e-9);
                assert_eq!(s.surface_cell(p.local - p.normal * 1e-4), p.cell);
            }
        }
    }

    #[test]
    fn sampled_volume_matches_area() {
        let dx = 0.01;
        for s in [
            Shape::rectangle(0.2, 0.13, 4),
            Shape::Circle {
                radius: 0.1,
                cells: 16,
            },
        ] {
            let v: Real = s.sample(dx, 1.0).iter().map(|p| p.volume).sum();
            assert!(
                (v - s.area()).abs() < 1e-9 * s.area().max(1.0),
                "{v} vs {}",
                s.area()
            );
        }
    }

    #[test]
    fn polygon_centroid_area_and_inertia() {
        let tri = Shape::Polygon {
            vertices: vec![
                Vec2::new(0.0, 0.0),
                Vec2::new(0.3, 0.0),
                Vec2::new(0.0, 0.3),
            ],
            cells_per_edge: 2,
            rectangle: None,
        };
        assert!((tri.area() - 0.045).abs() < 1e-12);
        assert!((tri.centroid() - Vec2::splat(0.1)).length() < 1e-12);
        let sq = Shape::rectangle(0.2, 0.2, 4);
        assert!((sq.polar_moment() - 0.2f64.powi(4) / 6.0).abs() < 1e-12);
        assert!(tri.sdf(Vec2::new(0.05, 0.05)) < 0.0);
        assert!((tri.sdf(Vec2::new(-0.1, 0.1)) - 0.1).abs() < 1e-12);
    }

    #[test]
    fn self_intersection_is_found() {
        let bow = [
            Vec2::new(0.0, 0.0),
            Vec2::new(1.0, 1.0),
            Vec2::new(1.0, 0.0),
            Vec2::new(0.0, 1.0),
        ];
        assert!(self_intersects(&bow));
        let sq = [
            Vec2::new(0.0, 0.0),
            Vec2::new(1.0, 0.0),
            Vec2::new(1.0, 1.0),
            Vec2::new(0.0, 1.0),
        ];
        assert!(!self_intersects(&sq));
    }
}

/// Signed distance to an axis-aligned box `c +- h` (m).
pub(crate) fn box_sdf(p: Vec2, c: Vec2, h: Vec2) -> Real {
    let d = (p - c).abs() - h;
    d.max(Vec2::ZERO).length() + d.x.max(d.y).min(0.0)
}
