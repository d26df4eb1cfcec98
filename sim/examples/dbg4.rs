use sim::grid::*;
fn main() {
    let (length, height, _d) = (2.2, 0.41, 0.1);
    let l = Layout::of_box(length, height, 0.1 / 16.0);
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
    struct Cyl;
    impl Solids for Cyl {
        fn sample(&self, x: sim::units::Vec2) -> SolidSample {
            SolidSample {
                distance: (x - sim::units::Vec2::new(0.2, 0.2)).length() - 0.05,
                velocity: sim::units::Vec2::ZERO,
                owner: Owner::Object,
            }
        }
    }
    f.solids = FaceSolids::sample(&l, &Cyl, l.dx.max(l.dy));
    for k in 0..1200 {
        let r = f.step(0.0045);
        if k >= 18 && k <= 26 {
            let mut best = (0.0f64, 0isize, 0isize);
            for j in -2..(l.ny as isize + 2) {
                for i in -2..(l.nx as isize + 3) {
                    let v = f.vel.u.at(i, j).abs();
                    if v > best.0 {
                        best = (v, i, j);
                    }
                }
            }
            let mut bv = (0.0f64, 0isize, 0isize);
            for j in -2..(l.ny as isize + 3) {
                for i in -2..(l.nx as isize + 2) {
                    let v = f.vel.v.at(i, j).abs();
                    if v > bv.0 {
                        bv = (v, i, j);
                    }
                }
            }
            println!(
                "{k} u max {:?} v max {:?} nx {} ny {}",
                best, bv, l.nx, l.ny
            );
        }
        if k % 50 == 0 || !r.poisson[1].converged {
            println!(
                "{k} umax {:.3e} vmax {:.3e} {:?}",
                f.vel.u.max_abs(),
                f.vel.v.max_abs(),
                r.poisson[1]
            );
        }
    }
}
