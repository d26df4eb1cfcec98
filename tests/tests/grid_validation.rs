//! The grid method against exact and published solutions. Each test names its source and
//! states the measured value next to its tolerance (run with `--nocapture` to see them).

use sim::grid::{Boundaries, Flow, Layout};
use sim::units::Real;
use std::f64::consts::PI;

/// Taylor-Green vortex in a doubly periodic unit box (Taylor & Green 1937): the exact solution
/// `u = -cos(kx) sin(ky) e^{-2 nu k^2 t}`, `v = sin(kx) cos(ky) e^{-2 nu k^2 t}` at Re = 1/(nu k)
/// ~ 16. Returns the largest error of `u` at t = 0.5.
fn taylor_green_error(n: usize) -> Real {
    let nu = 0.01;
    let l = Layout::of_box(1.0, 1.0, 1.0 / n as Real);
    let bc = Boundaries {
        periodic: [true, true],
        ..Boundaries::closed()
    };
    let mut f = Flow::new(l, bc, nu, 1000.0);
    let k = 2.0 * PI;
    let exact = |x: Real, y: Real, t: Real| {
        let d = (-2.0 * nu * k * k * t).exp();
        (
            -(k * x).cos() * (k * y).sin() * d,
            (k * x).sin() * (k * y).cos() * d,
        )
    };
    for j in 0..l.ny() {
        for i in 0..=l.nx() {
            let p = l.u_face(i, j);
            f.vel.c[0].set(i as isize, j as isize, exact(p.x, p.y, 0.0).0);
        }
    }
    for j in 0..=l.ny() {
        for i in 0..l.nx() {
            let p = l.v_face(i, j);
            f.vel.c[1].set(i as isize, j as isize, exact(p.x, p.y, 0.0).1);
        }
    }
    // The same dt for every grid, so the error measured is the spatial one.
    let dt = 0.2 / 64.0;
    let steps = (0.5 / dt) as usize;
    for _ in 0..steps {
        let r = f.step(dt);
        assert!(r.poisson.iter().all(|p| p.converged), "{r:?}");
    }
    let t = steps as Real * dt;
    let mut err: Real = 0.0;
    for j in 0..l.ny() {
        for i in 0..l.nx() {
            let p = l.u_face(i, j);
            let e = (f.vel.c[0].at(i as isize, j as isize) - exact(p.x, p.y, t).0).abs();
            assert!(e.is_finite());
            err = err.max(e);
        }
    }
    err
}

#[test]
fn taylor_green_vortex_converges_at_second_order() {
    let e: Vec<Real> = [16, 32, 64]
        .iter()
        .map(|n| taylor_green_error(*n))
        .collect();
    let orders: Vec<Real> = e.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    println!("Taylor-Green max |u| error at 16, 32, 64 cells: {e:?}; observed orders {orders:?}");
    // Second order at least (the limiter only clips at the vortex extrema): measured 3.3, 4.0.
    assert!(orders.iter().all(|p| *p >= 1.8), "orders {orders:?}");
    // Amplitude decays to e^{-2 nu k^2 t} = 0.67; at 64 cells the error is under 0.1% of it.
    assert!(e[2] < 1e-3 * 0.67, "error {}", e[2]);
}

/// Ghia, Ghia & Shin (1982), table I: `u` on the vertical centre line of the lid-driven cavity
/// at Re = 100, `(y, u)`.
const GHIA_RE100_U: [(Real, Real); 10] = [
    (0.9688, 0.78871),
    (0.9531, 0.68717),
    (0.8516, 0.23151),
    (0.7344, 0.00332),
    (0.6172, -0.13641),
    (0.5000, -0.20581),
    (0.4531, -0.21090),
    (0.2813, -0.15662),
    (0.1719, -0.10150),
    (0.0625, -0.04192),
];
/// Table II: `v` on the horizontal centre line, its extremes `(x, v)`.
const GHIA_RE100_V: [(Real, Real); 3] = [(0.2344, 0.17527), (0.5000, 0.05454), (0.8047, -0.24533)];

#[test]
fn lid_driven_cavity_matches_ghia_ghia_shin_at_re_100() {
    let n = 64;
    let l = Layout::of_box(1.0, 1.0, 1.0 / n as Real);
    let bc = Boundaries {
        lid_speed: 1.0,
        ..Boundaries::closed()
    };
    let mut f = Flow::new(l, bc, 0.01, 1.0);
    // CFL 0.2 and viscous number nu dt / dx^2 = 0.13 (explicit limit 0.25).
    let dt = 0.2 / n as Real;
    let mut t = 0.0;
    let mut change = Real::INFINITY;
    // `change` starts infinite and turns NaN if the run blows up: both keep the loop going.
    while t < 30.0 && (change.is_nan() || change >= 1e-5) {
        let before = f.vel.clone();
        f.step(dt);
        t += dt;
        change = f.vel.c[0]
            .data
            .iter()
            .zip(&before.c[0].data)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, Real::max)
            / dt;
    }
    println!("cavity steady to {change:.1e} 1/s at t = {t:.1}");
    assert!(change < 1e-4, "not steady: {change}");
    let mut worst: Real = 0.0;
    for (y, u_ref) in GHIA_RE100_U {
        let u = f.vel.sample(&l, sim::units::Vec2::new(0.5, y)).x;
        println!("u(0.5, {y}) = {u:.4}, Ghia {u_ref:.4}");
        assert!(u.is_finite());
        worst = worst.max((u - u_ref).abs());
    }
    for (x, v_ref) in GHIA_RE100_V {
        let v = f.vel.sample(&l, sim::units::Vec2::new(x, 0.5)).y;
        println!("v({x}, 0.5) = {v:.4}, Ghia {v_ref:.4}");
        assert!(v.is_finite());
        worst = worst.max((v - v_ref).abs());
    }
    // Ghia's 129 x 129 solution is itself accurate to about 0.5% of the lid speed; 64 cells
    // second order should stay within 2%.
    println!("largest difference from Ghia et al.: {worst:.4} of the lid speed");
    assert!(worst < 0.02, "{worst}");
}

/// A fixed cylinder for the channel benchmark.
struct Cylinder(sim::scene::Object);

impl sim::grid::Solids for Cylinder {
    fn sample(&self, x: [Real; 2]) -> sim::grid::SolidSample {
        let x = sim::units::Vec2::from_array(x);
        sim::grid::SolidSample {
            distance: self.0.sdf(x),
            velocity: [0.0; 2],
            owner: sim::grid::Owner::Object,
        }
    }
}

/// Schafer & Turek (1996), benchmark 2D-1: a cylinder (D = 0.1 m, centre (0.2, 0.2) m) in a
/// 2.2 x 0.41 m channel, parabolic inflow with U_max = 0.3 m/s, nu = 1e-3 m^2/s, rho = 1:
/// Re = 20, steady. Published: C_D in 5.57-5.59, C_L in 0.0104-0.0110 (C = 2 F / (rho U^2 D),
/// U = 0.2 m/s the mean inflow). The band's relaxation time is the product's rule with the
/// inflow's peak speed as the scale. At D / dx = 16:
/// - the flow's momentum exchange with the cylinder (the immersed-boundary forcing, a fixed
///   object's load of record since 0.3.3) gives C_D within 2% (measured 5.476, 1.9% low;
///   zeroth-order BDIM at this step gave 5.581, its band a little stiffer); issue 31's 1% at
///   this cell is not met;
/// - the surface integral of pressure and wall shear (eqs. 4.7-4.8, the cells' split and the
///   cross-check) is first order in the cell size where viscous traction is a third of the
///   drag: measured 5.421, 2.8% low (5.32 with zeroth-order BDIM); bounded here at 6%. (At the
///   scenes' Reynolds numbers pressure dominates and the two agree within a few per cent,
///   `surface_and_forcing_moments_agree`.)
/// - the lift, 500 times smaller than the drag, converges slowly and has the wrong sign at 16
///   cells (measured -0.019 by the forcing, -0.006 by the surface; zeroth-order BDIM -0.033,
///   +0.028, +0.018 at 16, 24, 32 cells per diameter); only its size is bounded, under 1% of
///   the drag. (Issue 31 item 5: the surface integral made second order.)
#[test]
fn cylinder_in_a_channel_matches_schafer_turek_2d1() {
    use sim::geometry::Shape;
    let (length, height, d) = (2.2, 0.41, 0.1);
    let l = Layout::of_box(length, height, d / 16.0);
    let u_max = 0.3;
    let inflow: Vec<Real> = (0..l.ny())
        .map(|j| {
            let y = (j as Real + 0.5) * l.dy();
            4.0 * u_max * y * (height - y) / (height * height)
        })
        .collect();
    let bc = Boundaries {
        inflow: Some(inflow.clone()),
        ..Boundaries::closed()
    };
    let mut f = Flow::new(l, bc, 1e-3, 1.0);
    f.relaxation_time = Some(sim::grid::relaxation_time(l.dx(), u_max));
    // Start from the inflow profile everywhere (the cylinder's blend takes it out there).
    for (j, u) in inflow.iter().enumerate() {
        for i in 0..=l.nx() {
            f.vel.c[0].set(i as isize, j as isize, *u);
        }
    }
    let cylinder = sim::scene::Object {
        shape: Shape::Circle {
            radius: 0.5 * d,
            cells: 16,
        },
        position: sim::units::Vec2::new(0.2, 0.2),
        angle: 0.0,
        motion: sim::scene::Motion::Fixed,
        density: 1.0,
        compliance: None,
    };
    let eps = sim::grid::smoothing_half_width(&l);
    f.solids = sim::grid::FaceSolids::sample(&l, &Cylinder(cylinder.clone()), eps);
    let surface = sim::grid::surface::ObjectSurface::new(
        &l,
        &cylinder,
        eps,
        sim::grid::surface::Quadrature::AtCells,
    );
    // The grid method's own step rule at CFL 0.5: advective and viscous limits.
    let dt = (0.5 * l.dx() / (1.5 * u_max)).min(0.5 * 0.25 * l.dx() * l.dx() / 1e-3);
    let mut t = 0.0;
    let mut last = (0.0, 0.0);
    let mut change = Real::INFINITY;
    while t < 8.0 && (change.is_nan() || change >= 1e-5) {
        let r = f.step(dt);
        assert!(r.poisson.iter().all(|p| p.converged), "{r:?}");
        t += dt;
        let force = surface.surface_loads(&f).force;
        change = (force.x - last.0).abs().max((force.y - last.1).abs()) / dt / force.x.abs();
        last = (force.x, force.y);
    }
    let coefficient = |force: Real| 2.0 * force / (0.2 * 0.2 * d);
    let (cd_surface, cl_surface) = (coefficient(last.0), coefficient(last.1));
    let (forcing, _) = sim::grid::loads::object_forcing_load(&f, &cylinder, dt, None);
    let (cd, cl) = (coefficient(forcing.x), coefficient(forcing.y));
    println!(
        "Schafer-Turek 2D-1 at D/dx = 16, t = {t:.2} s (rate {change:.1e}/s): forcing C_D = \
         {cd:.4}, C_L = {cl:.4}; surface integral C_D = {cd_surface:.3}, C_L = {cl_surface:.4}; \
         published 5.57-5.59, 0.0104-0.0110"
    );
    assert!((cd - 5.58).abs() <= 0.02 * 5.58, "C_D {cd}");
    assert!(
        (cd_surface - 5.58).abs() <= 0.06 * 5.58,
        "surface C_D {cd_surface}"
    );
    assert!(
        cl.abs() < 0.01 * cd && cl_surface.abs() < 0.01 * cd,
        "C_L {cl}, {cl_surface}"
    );
}

/// A body turning about its centre, prescribed: `omega = alpha t`.
struct Turning {
    body: sim::scene::Object,
    omega: Real,
}

impl sim::grid::Solids for Turning {
    fn sample(&self, x: [Real; 2]) -> sim::grid::SolidSample {
        let x = sim::units::Vec2::from_array(x);
        sim::grid::SolidSample {
            distance: self.body.sdf(x),
            velocity: (sim::units::perp(x - self.body.position) * self.omega).to_array(),
            owner: sim::grid::Owner::Object,
        }
    }
}

/// The moment on an elliptic plate (semi-axes a = 0.1 m, b = 0.02 m) turned from rest about its
/// centre at a constant angular acceleration alpha, in still water: in ideal flow the water's
/// reaction is its added moment of inertia, `M = -rho pi (a^2 - b^2)^2 / 8 alpha` (Lamb,
/// Hydrodynamics, art. 72; `rho pi a^4 / 8` for a flat plate), which holds at early times while
/// the plate has turned too little to shed vorticity. The band's relaxation time follows the
/// product's rule (from the fastest point, the tip at the end). Measured, as a share of Lamb's
/// value: 0.867 at 1 cm cells, 0.980 at 5 mm, 1.012 at 2.5 mm (steps of 2 ms), and at 5 mm
/// 0.9793, 0.9803 and 0.9802 with steps of 4, 2 and 1 ms. Zeroth-order BDIM, whose band
/// stiffens as the step shrinks, gave 1.185, 1.217 and 1.244 at 5 mm with the same steps.
/// Required: 5 mm within 5% of Lamb (issue 31) and closer than 1 cm, and within 1% of itself
/// from 4 ms to 1 ms steps.
#[test]
fn turning_plate_feels_its_added_moment_of_inertia() {
    use sim::geometry::Shape;
    let (a, b, alpha, rho): (Real, Real, Real, Real) = (0.1, 0.02, 1.0, 1000.0);
    let ideal = -rho * PI * (a * a - b * b).powi(2) / 8.0 * alpha;
    let vertices: Vec<sim::units::Vec2> = (0..96)
        .map(|k| {
            let t = 2.0 * PI * k as Real / 96.0;
            sim::units::Vec2::new(a * t.cos(), b * t.sin())
        })
        .collect();
    let moment_at = |spacing: Real, dt: Real| {
        let l = Layout::of_box(1.0, 1.0, spacing);
        let mut f = Flow::new(l, Boundaries::closed(), 1e-6, rho);
        // The product's rule: the relaxation time from the fastest point, the tip at the end.
        f.relaxation_time = Some(sim::grid::relaxation_time(spacing, alpha * 0.1 * a));
        let mut body = sim::scene::Object {
            shape: Shape::Polygon {
                vertices: vertices.clone(),
                cells_per_edge: 1,
                rectangle: None,
            },
            position: sim::units::Vec2::new(0.5, 0.5),
            angle: 0.0,
            motion: sim::scene::Motion::Fixed,
            density: rho,
            compliance: None,
        };
        let eps = sim::grid::smoothing_half_width(&l);
        let steps = (0.1 / dt).round() as usize;
        let mut moments = Vec::new();
        for k in 1..=steps {
            let t = k as Real * dt;
            body.angle = 0.5 * alpha * t * t;
            let turning = Turning {
                body: body.clone(),
                omega: alpha * t,
            };
            f.solids = sim::grid::FaceSolids::sample(&l, &turning, eps);
            let r = f.step(dt);
            assert!(r.poisson.iter().all(|p| p.converged), "{r:?}");
            let surface = sim::grid::surface::ObjectSurface::new(
                &l,
                &body,
                eps,
                sim::grid::surface::Quadrature::AtCells,
            );
            moments.push(surface.surface_loads(&f).moment);
        }
        // The second half of the 0.1 s (the first steps start the motion impulsively).
        moments[steps / 2..].iter().sum::<Real>() / (steps - steps / 2) as Real
    };
    let (coarse, fine) = (moment_at(0.01, 0.002), moment_at(0.005, 0.002));
    let (long, short) = (moment_at(0.005, 0.004), moment_at(0.005, 0.001));
    println!(
        "turning plate: M = {coarse:.5} (1 cm), {fine:.5} (5 mm; {long:.5} and {short:.5} with \
         4 and 1 ms steps) N m/m; ideal added inertia {ideal:.5}"
    );
    assert!(
        (fine - ideal).abs() < (coarse - ideal).abs(),
        "not converging: {coarse}, {fine}"
    );
    assert!(((fine - ideal) / ideal).abs() <= 0.05, "{fine} vs {ideal}");
    assert!(((long - short) / short).abs() <= 0.01, "{long} vs {short}");
}

/// A circle moving with prescribed velocity `(a t, 0)`.
struct Accelerating {
    centre: sim::units::Vec2,
    radius: Real,
    speed: Real,
}

impl sim::grid::Solids for Accelerating {
    fn sample(&self, x: [Real; 2]) -> sim::grid::SolidSample {
        let x = sim::units::Vec2::from_array(x);
        sim::grid::SolidSample {
            distance: (x - self.centre).length() - self.radius,
            velocity: [self.speed, 0.0],
            owner: sim::grid::Owner::Object,
        }
    }
}

/// A circle (radius 0.05 m) accelerated from rest along a line at 1 m/s^2 in the still water
/// of the closed 1 m tank: in ideal flow the water pushes back with its added mass,
/// `F = -m_a a`, `m_a = rho pi r^2` unconfined (Lamb, Hydrodynamics, art. 68) times the
/// confinement of the tank, `(R^2 + r^2) / (R^2 - r^2)` for a concentric circular tank of
/// radius R (Lamb art. 71; a 1 m square taken as the circle of its area, R = 1 / sqrt(pi):
/// +1.6%). It holds while the circle has moved a fraction of its radius (5 mm in 0.1 s). The
/// band's relaxation time follows the product's rule (the final speed, 0.1 m/s). Measured, as a
/// share of the confined value, over the second half of the 0.1 s: 1.105 at 1 cm, 1.0905 at 5 mm
/// (1.0899 and 1.0904 with 4 and 1 ms steps), 1.0665 at 2.5 mm: the smoothed circle is about
/// half a cell too large, and issue 31's 5% at 5 mm is not met (the turning plate, whose
/// relaxation time is ten times longer by the same rule, meets it: the penalised band's
/// stiffness sets the effective size under acceleration). Required: the error shrinking with
/// the cell, under 10% at 5 mm, and within 1% of itself from 4 ms to 1 ms steps.
#[test]
fn accelerated_circle_feels_its_added_mass() {
    let (r, accel, rho): (Real, Real, Real) = (0.05, 1.0, 1000.0);
    let big = 1.0 / PI.sqrt();
    let confined = rho * PI * r * r * (big * big + r * r) / (big * big - r * r);
    let ideal = -confined * accel;
    let force_at = |spacing: Real, dt: Real| {
        let l = Layout::of_box(1.0, 1.0, spacing);
        let mut f = Flow::new(l, Boundaries::closed(), 1e-6, rho);
        f.relaxation_time = Some(sim::grid::relaxation_time(spacing, accel * 0.1));
        let eps = sim::grid::smoothing_half_width(&l);
        let steps = (0.1 / dt).round() as usize;
        let start = sim::units::Vec2::new(0.5, 0.5);
        let mut forces = Vec::new();
        for k in 1..=steps {
            let t = k as Real * dt;
            let centre = start + sim::units::Vec2::new(0.5 * accel * t * t, 0.0);
            let body = Accelerating {
                centre,
                radius: r,
                speed: accel * t,
            };
            f.solids = sim::grid::FaceSolids::sample(&l, &body, eps);
            let rep = f.step(dt);
            assert!(rep.poisson.iter().all(|p| p.converged), "{rep:?}");
            let object = sim::scene::Object {
                shape: sim::geometry::Shape::Circle {
                    radius: r,
                    cells: 16,
                },
                position: centre,
                angle: 0.0,
                motion: sim::scene::Motion::Fixed,
                density: rho,
                compliance: None,
            };
            let surface = sim::grid::surface::ObjectSurface::new(
                &l,
                &object,
                eps,
                sim::grid::surface::Quadrature::AtCells,
            );
            let (forcing, _) =
                sim::grid::loads::forcing_load(&f, sim::grid::Owner::Object, centre, dt, |_| {
                    sim::units::Vec2::new(accel, 0.0)
                });
            forces.push((surface.surface_loads(&f).force.x, forcing.x));
        }
        let mean = |pick: fn(&(Real, Real)) -> Real| {
            forces[steps / 2..].iter().map(pick).sum::<Real>() / (steps - steps / 2) as Real / ideal
        };
        (mean(|f| f.0), mean(|f| f.1))
    };
    let ((coarse, _), (fine, _)) = (force_at(0.01, 0.002), force_at(0.005, 0.002));
    let ((long, forcing_long), (short, forcing_short)) =
        (force_at(0.005, 0.004), force_at(0.005, 0.001));
    let (finest, _) = force_at(0.0025, 0.002);
    let msg = format!(
        "accelerated circle, force / confined added-mass force: {coarse:.4} (1 cm), {fine:.4} \
         (5 mm; {long:.4} and {short:.4} with 4 and 1 ms steps), {finest:.4} (2.5 mm); the \
         forcing's {forcing_long:.4} and {forcing_short:.4} (5 mm, 4 and 1 ms)"
    );
    println!("{msg}");
    // The forcing's cross-check holds the water inside the body by its fluid fraction, which
    // does not depend on the step (by the penalised weight it moved by 4.9% from 4 to 1 ms at
    // 1 cm); it reads high on an accelerating body (measured 1.19 at 5 mm), the reason a moving
    // object's load of record is the surface integral.
    assert!(
        ((forcing_long - forcing_short) / forcing_short).abs() <= 0.01,
        "{msg}"
    );
    assert!((fine - 1.0).abs() <= 0.10, "{msg}");
    assert!((fine - 1.0).abs() < (coarse - 1.0).abs(), "{msg}");
    assert!((finest - 1.0).abs() < (fine - 1.0).abs(), "{msg}");
    assert!(((long - short) / short).abs() <= 0.01, "{msg}");
}
