use sim::grid::*;
use sim::units::Vec2;
struct Cyl(sim::scene::Object);
impl Solids for Cyl {
    fn sample(&self, x: Vec2) -> SolidSample {
        SolidSample {
            distance: self.0.sdf(x),
            velocity: Vec2::ZERO,
            owner: Owner::Object,
        }
    }
}
fn main() {
    let n: f64 = std::env::args().nth(1).unwrap().parse().unwrap();
    let (length, height, d) = (2.2, 0.41, 0.1);
    let l = Layout::of_box(length, height, d / n);
    let inflow: Vec<f64> = (0..l.ny)
        .map(|j| {
            let y = (j as f64 + 0.5) * l.dy;
            4.0 * 0.3 * y * (height - y) / (height * height)
        })
        .collect();
    let bc = Boundaries {
        inflow: Some(inflow.clone()),
        ..Boundaries::closed()
    };
    let mut f = Flow::new(l, bc, 1e-3, 1.0);
    for j in 0..l.ny {
        for i in 0..=l.nx {
            f.vel.u.set(i as isize, j as isize, inflow[j]);
        }
    }
    let cyl = sim::scene::Object {
        shape: sim::geometry::Shape::Circle {
            radius: 0.05,
            cells: 16,
        },
        position: Vec2::new(0.2, 0.2),
        angle: 0.0,
        motion: sim::scene::Motion::Fixed,
        density: 1.0,
        compliance: None,
    };
    f.solids = FaceSolids::sample(&l, &Cyl(cyl.clone()), l.dx.max(l.dy));
    let dt = (0.5 * l.dx / 0.45f64).min(0.125 * l.dx * l.dx / 1e-3);
    let t0 = std::time::Instant::now();
    let mut t = 0.0;
    while t < 6.0 {
        f.step(dt);
        t += dt;
    }
    let rec = loads::forcing_loads(&f, &cyl, dt, None);
    println!(
        "D/h {n}: C_D {:.4} C_L {:.4} wall {:?}",
        rec.force.x / 0.002,
        rec.force.y / 0.002,
        t0.elapsed()
    );
}
