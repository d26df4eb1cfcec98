//! The grid method in 3D (issue 34, item 4) against exact and classical solutions: the same
//! solver as the 2D grid's, written once over the dimension. Each test names its source and
//! states the measured value next to its tolerance (run with `--nocapture` to see them).

use sim::grid::{for_each_index, Boundaries, Flow, Flow3, Layout};
use sim::units::Real;
use std::f64::consts::PI;

/// A periodic box of `n` cells with unit period along each axis.
fn periodic_box(n: [usize; 3]) -> (Layout<3>, Boundaries<3>) {
    let l = Layout {
        n,
        h: n.map(|n| 1.0 / n as Real),
        origin: [0.0; 3],
    };
    let bc = Boundaries {
        periodic: [true; 3],
        ..Boundaries::closed()
    };
    (l, bc)
}

/// Sets every face of `f` from `exact(x)` (component by component).
fn set_velocity(f: &mut Flow3, exact: &impl Fn([Real; 3]) -> [Real; 3]) {
    let l = f.layout;
    for c in 0..3 {
        let a = &mut f.vel.c[c];
        for_each_index([0; 3], l.faces(c).map(|n| n as isize), |p| {
            a.put(p, exact(l.face(c, p.map(|i| i as usize)))[c])
        });
    }
}

/// Largest error of any component against `exact`, over the interior faces.
fn velocity_error(f: &Flow3, exact: &impl Fn([Real; 3]) -> [Real; 3]) -> Real {
    let l = f.layout;
    let mut err: Real = 0.0;
    for c in 0..3 {
        for_each_index([0; 3], l.n.map(|n| n as isize), |p| {
            let e = (f.vel.c[c].get(p) - exact(l.face(c, p.map(|i| i as usize)))[c]).abs();
            assert!(e.is_finite(), "component {c} at {p:?}");
            err = err.max(e);
        });
    }
    err
}

/// Runs `f` to `t_end` with steps `dt`, every pressure solve converged.
fn run(f: &mut Flow3, dt: Real, t_end: Real) -> Real {
    let steps = (t_end / dt).round() as usize;
    for _ in 0..steps {
        let r = f.step(dt);
        assert!(r.poisson.iter().all(|p| p.converged), "{r:?}");
    }
    steps as Real * dt
}

/// The Taylor-Green vortex (Taylor & Green 1937) in the plane of axes `(a, b)` of a 3D
/// periodic box, uniform along the third: `u_a = -cos(k x_a) sin(k x_b) E`, `u_b = sin(k x_a)
/// cos(k x_b) E`, `E = e^{-2 nu k^2 t}`, an exact solution of the Navier-Stokes equations at
/// Re = 1/(nu k) ~ 16, the 2D test's. `n` cells across the plane, 4 along the third axis.
/// Returns the largest velocity error at t = 0.5, and the flow.
fn taylor_green_in_plane(n: usize, a: usize, b: usize) -> (Real, Flow3) {
    let nu = 0.01;
    let k = 2.0 * PI;
    let mut cells = [4; 3];
    cells[a] = n;
    cells[b] = n;
    let (l, bc) = periodic_box(cells);
    let mut f = Flow3::new(l, bc, nu, 1000.0);
    let exact = |t: Real| {
        move |x: [Real; 3]| {
            let d = (-2.0 * nu * k * k * t).exp();
            let mut v = [0.0; 3];
            v[a] = -(k * x[a]).cos() * (k * x[b]).sin() * d;
            v[b] = (k * x[a]).sin() * (k * x[b]).cos() * d;
            v
        }
    };
    set_velocity(&mut f, &exact(0.0));
    // The same dt for every grid, so the error measured is the spatial one.
    let t = run(&mut f, 0.2 / 64.0, 0.5);
    (velocity_error(&f, &exact(t)), f)
}

/// In each of the three planes of a 3D box the vortex decays as the exact solution, the error
/// falling at second order or better as the cells are halved (the 2D test measured 3.3 and 4.0
/// at these grids: the limiter only clips at the vortex extrema). Measured here: the same
/// errors in the three planes. And the (x, y) plane at 32 cells gives the 2D grid's field to
/// the pressure solves' tolerance: the 3D code is the 2D code with one more axis.
#[test]
fn taylor_green_vortex_decays_at_second_order_in_every_plane() {
    for (a, b) in [(0, 1), (1, 2), (2, 0)] {
        let e: Vec<Real> = [16, 32, 64]
            .iter()
            .map(|n| taylor_green_in_plane(*n, a, b).0)
            .collect();
        let orders: Vec<Real> = e.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
        println!(
            "Taylor-Green in plane ({a}, {b}): max error at 16, 32, 64 cells {e:?}; orders \
             {orders:.2?}"
        );
        assert!(orders.iter().all(|p| *p >= 1.8), "orders {orders:?}");
        // The amplitude decays to e^{-2 nu k^2 t} = 0.67; at 64 cells the error is under 0.1%
        // of it.
        assert!(e[2] < 1e-3 * 0.67, "error {}", e[2]);
    }
    // Against the 2D grid on the same cells.
    let n = 32;
    let (_, three) = taylor_green_in_plane(n, 0, 1);
    let l2 = Layout::of_box(1.0, 1.0, 1.0 / n as Real);
    let bc2 = Boundaries {
        periodic: [true, true],
        ..Boundaries::closed()
    };
    let mut two = Flow::new(l2, bc2, 0.01, 1000.0);
    for c in 0..2 {
        for_each_index([0; 2], l2.faces(c).map(|n| n as isize), |p| {
            let x = l2.face(c, p.map(|i| i as usize));
            let (k, s) = (2.0 * PI, [x[0], x[1]]);
            let v = [
                -(k * s[0]).cos() * (k * s[1]).sin(),
                (k * s[0]).sin() * (k * s[1]).cos(),
            ];
            two.vel.c[c].put(p, v[c]);
        });
    }
    let dt: Real = 0.2 / 64.0;
    for _ in 0..(0.5 / dt).round() as usize {
        two.step(dt);
    }
    let mut worst: Real = 0.0;
    for c in 0..2 {
        for_each_index([0; 2], l2.n.map(|n| n as isize), |p| {
            for z in 0..4 {
                let d = two.vel.c[c].get(p) - three.vel.c[c].get([p[0], p[1], z]);
                worst = worst.max(d.abs());
            }
        });
    }
    let third = three.vel.c[2].max_abs();
    println!(
        "3D (x, y) plane against the 2D grid at 32 cells: largest difference {worst:.2e}; the \
         third component's largest {third:.2e}"
    );
    // Both within the pressure solves' tolerance (1e-6 of the residual) of the amplitude.
    assert!(worst < 1e-6, "{worst}");
    assert!(third < 1e-6, "the third component stays zero: {third}");
}

/// A genuinely three-dimensional Stokes mode in a periodic box, `u = A sin(kx) cos(ky)
/// cos(kz)`, `v = -A cos(kx) sin(ky) cos(kz)`, `w = 0` (the Taylor-Green vortex's initial
/// field, 1937): divergence-free and an eigenfunction of the Laplacian, so at an amplitude
/// small enough that convection does not matter (Re = A / (nu k) = 1.6e-3 here) it decays as
/// `e^{-3 nu k^2 t}`. This tests the 3D viscous operator and projection together, every axis
/// coupled. Measured: error 9.5e-3, 2.7e-3, 7.0e-4 of the amplitude at 8, 16, 32 cells.
#[test]
fn a_three_dimensional_stokes_mode_decays_at_the_viscous_rate() {
    let (nu, amplitude, k) = (0.01, 1e-4, 2.0 * PI);
    let error_at = |n: usize| {
        let (l, bc) = periodic_box([n; 3]);
        let mut f = Flow3::new(l, bc, nu, 1000.0);
        let exact = |t: Real| {
            move |x: [Real; 3]| {
                let d = amplitude * (-3.0 * nu * k * k * t).exp();
                let (s, c) = (x.map(|x| (k * x).sin()), x.map(|x| (k * x).cos()));
                [s[0] * c[1] * c[2] * d, -c[0] * s[1] * c[2] * d, 0.0]
            }
        };
        set_velocity(&mut f, &exact(0.0));
        let t = run(&mut f, 0.1 / 32.0, 0.25);
        velocity_error(&f, &exact(t)) / amplitude
    };
    let e = [error_at(8), error_at(16), error_at(32)];
    let orders: Vec<Real> = e.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    println!("3D Stokes mode: max error / amplitude at 8, 16, 32 cells {e:?}; orders {orders:.2?}");
    // Second order once the mode has a few cells per wavelength (measured 1.81, then 1.95).
    assert!(orders[0] >= 1.7 && orders[1] >= 1.9, "orders {orders:?}");
    // The decay over the run is e^{-0.30} = 0.74; at 32 cells the error is under 1% of the
    // amplitude.
    assert!(e[2] < 1e-2, "error {}", e[2]);
}

/// The pressure's force along x on an accelerated body (radius 5 cm, 1 m/s^2 from rest, over the
/// second half of 0.1 s) as a share of `ideal`, in a closed box of `side` at `spacing` and step
/// `dt`, in `D` dimensions: a circle in 2D, a sphere in 3D.
fn accelerated_body_force<const D: usize>(
    side: Real,
    spacing: Real,
    dt: Real,
    ideal: Real,
    immersion: sim::grid::Immersion,
) -> Real {
    let (r, accel, rho) = (0.05, 1.0, 1000.0);
    let l = Layout::<D>::over([side; D], spacing);
    let mut f = sim::grid::GridFlow::<D>::new(l, Boundaries::closed(), 1e-6, rho);
    f.relaxation_time = Some(sim::grid::relaxation_time(spacing, accel * 0.1));
    let eps = sim::grid::smoothing_half_width(&l);
    let steps = (0.1 / dt).round() as usize;
    let mut forces = Vec::new();
    for k in 1..=steps {
        let t = k as Real * dt;
        let mut centre = [0.5 * side; D];
        centre[0] += 0.5 * accel * t * t;
        let body = Accelerating {
            centre,
            radius: r,
            speed: accel * t,
        };
        f.solids = sim::grid::FaceSolids::sample_for(&l, &body, eps, immersion);
        let rep = f.step(dt);
        assert!(rep.poisson.iter().all(|p| p.converged), "{rep:?}");
        let mut force = [0.0; D];
        sim::grid::loads::pressure_on_faces(&f, sim::grid::Owner::Object, |_, c, v| force[c] += v);
        let across: Real = force[1..].iter().map(|f| f.abs()).sum();
        assert!(across < 1e-3 * force[0].abs(), "{force:?}");
        forces.push(force[0]);
    }
    forces[steps / 2..].iter().sum::<Real>() / (steps - steps / 2) as Real / ideal
}

/// A circle or sphere moving with prescribed velocity `(a t, 0, ...)`.
struct Accelerating<const D: usize> {
    centre: [Real; D],
    radius: Real,
    speed: Real,
}

impl<const D: usize> sim::grid::Solids<D> for Accelerating<D> {
    fn sample(&self, x: [Real; D]) -> sim::grid::SolidSample<D> {
        let d2: Real = (0..D).map(|a| (x[a] - self.centre[a]).powi(2)).sum();
        let mut velocity = [0.0; D];
        velocity[0] = self.speed;
        sim::grid::SolidSample {
            distance: d2.sqrt() - self.radius,
            velocity,
            owner: sim::grid::Owner::Object,
        }
    }
}

/// A sphere (radius 5 cm) accelerated from rest along a line at 1 m/s^2 in the still water of a
/// closed 0.3 m cube: in ideal flow the water pushes back with its added mass, `F = -m_a a`,
/// `m_a = C_a rho V` with `C_a = 1/2` unconfined (Lamb, Hydrodynamics, art. 92), times the
/// confinement of a concentric spherical envelope of radius `R`, `(R^3 + 2 r^3) / (R^3 - r^3)`
/// (ibid.; the cube taken as the sphere of its volume, R = 0.186 m: +5.9%). It holds while the
/// sphere has moved a fraction of its radius (5 mm in 0.1 s). The load is the pressure's,
/// integrated over the smoothed inside (`loads::pressure_on_faces`; on the 2D circle it gives
/// the surface integral's added mass to 0.2%): the flow is nearly inviscid. The band's
/// relaxation time follows the product's rule (the final speed, 0.1 m/s).
///
/// Measured with the zeroth-order blend: 1.156 at 1 cm, 1.139 at 5 mm (1.154 and 1.156 with 4
/// and 1 ms steps at 1 cm). The smoothed body acts as a larger one, as the 2D circle does (its
/// test: 1.09 at 5 mm). An added mass goes as the radius squared in 2D and cubed in 3D, so the
/// two give an effective radius: 4.4% too large at 5 mm in both, 0.44 cells. Required: the
/// sphere's effective radius within 5% of the true one at 5 mm and within 0.5% of the circle's
/// on the same cells, the error shrinking with the cell, and the force within 1% of itself from
/// 4 ms to 1 ms steps.
///
/// The first-order blend (the 3D grid's since 0.4.15, `Immersion::FirstOrder`) carries the
/// fluid's profile across the band: measured 1.107 at 1 cm and 1.101 at 5 mm, an effective
/// radius 3.45% and 3.26% too large (zeroth order: 4.95% and 4.44%). Required: at most 0.8 of
/// the zeroth order's excess at both cells and still shrinking with the cell. In this test the
/// band is soft (a 2 ms step is 0.04-0.08 of the relaxation time), so the first-order term acts
/// at that share of its strength; the product's runs step at about the relaxation time.
#[test]
fn accelerated_sphere_feels_its_added_mass() {
    use sim::grid::Immersion::{FirstOrder, ZerothOrder};
    let (r, rho, side) = (0.05, 1000.0, 0.3);
    let big = side * (3.0 / (4.0 * PI)).cbrt();
    let (r3, b3) = (r * r * r, big * big * big);
    let ideal = -0.5 * rho * 4.0 / 3.0 * PI * r3 * (b3 + 2.0 * r3) / (b3 - r3);
    let sphere =
        |spacing, dt, immersion| accelerated_body_force::<3>(side, spacing, dt, ideal, immersion);
    let (coarse, fine) = (
        sphere(0.01, 0.002, ZerothOrder),
        sphere(0.005, 0.002, ZerothOrder),
    );
    let (long, short) = (
        sphere(0.01, 0.004, ZerothOrder),
        sphere(0.01, 0.001, ZerothOrder),
    );
    let (coarse1, fine1) = (
        sphere(0.01, 0.002, FirstOrder),
        sphere(0.005, 0.002, FirstOrder),
    );
    // The 2D circle in the 1 m tank (its own test's setting and confinement).
    let big2 = 1.0 / PI.sqrt();
    let ideal2 = -rho * PI * r * r * (big2 * big2 + r * r) / (big2 * big2 - r * r);
    let circle = accelerated_body_force::<2>(1.0, 0.005, 0.002, ideal2, ZerothOrder);
    let radius = |f: Real| f.cbrt() - 1.0;
    let (radius3, radius2) = (radius(fine), circle.sqrt() - 1.0);
    let msg = format!(
        "accelerated sphere, force / confined added-mass force: {coarse:.4} (1 cm; {long:.4} and \
         {short:.4} with 4 and 1 ms steps), {fine:.4} (5 mm); effective radius {:.2}% too large \
         at 5 mm against the circle's {:.2}%; first order {coarse1:.4} and {fine1:.4}, radius \
         {:.2}% and {:.2}% too large (zeroth {:.2}% and {:.2}%)",
        100.0 * radius3,
        100.0 * radius2,
        100.0 * radius(coarse1),
        100.0 * radius(fine1),
        100.0 * radius(coarse),
        100.0 * radius3,
    );
    println!("{msg}");
    assert!((fine - 1.0).abs() < (coarse - 1.0).abs(), "{msg}");
    assert!(radius3.abs() <= 0.05, "{msg}");
    assert!((radius3 - radius2).abs() <= 0.005, "{msg}");
    assert!(((long - short) / short).abs() <= 0.01, "{msg}");
    assert!(radius(coarse1).abs() <= 0.8 * radius(coarse).abs(), "{msg}");
    assert!(radius(fine1).abs() <= 0.8 * radius3.abs(), "{msg}");
    assert!(radius(fine1).abs() < radius(coarse1).abs(), "{msg}");
}

/// The two-finger 3D scene of `tests/scenes/good` with its fingers' speeds changed by `edit`.
fn two_finger_scene(edit: impl Fn(&mut serde_json::Value)) -> sim::scene::Scene3d {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(root.join("scenes/good/two_finger_3d.json")).expect("scene");
    let mut v: serde_json::Value = serde_json::from_str(&text).expect("JSON");
    edit(&mut v);
    let spec = sim::scene::parse_spec3d(&v.to_string()).expect("parses");
    sim::scene::Scene3d::check(&spec).expect("checks")
}

/// The 3D hand closing on a held cube (issue 34 item 4). Two opposed fingers in one plane
/// through the cube's centre, mirror images of each other across a second plane through it:
/// by both mirrors the moment vector on the cube vanishes (a reflection reverses an axial
/// vector's components along its plane), and the force lies along the approach. With the thumb
/// closing at half the index's speed the scene has one mirror left (the fingers' plane): the
/// moment lies along its normal (z), and the mirrored hand (index and thumb swapped across x)
/// gets the mirrored moment, `(M_x, -M_y, -M_z)`. The tank is 41 cells wide and deep with the
/// cube in the middle cell, so that the grid, its walls and its red-black ordering are mirror
/// symmetric too (a 40-cell tank puts the walls half a cell off the mirror, which alone left
/// 1.4% of the asymmetric moment on the symmetric pinch). Zero here means small against the
/// asymmetric scene's moment: the pressure solves stop at a tolerance. Measured at 1 cm: the
/// symmetric pinch's mean moment 3.4e-8 N m against the asymmetric one's 1.34e-4 (2.5e-4 of
/// it), the mirrored hand's within 3.2e-8 of the mirror image, the sideways force 1.7e-4 of the
/// approach's; required: 1e-3 of the asymmetric moment (of the approach's force).
#[test]
fn a_symmetric_pinch_gives_no_moment_and_a_mirrored_hand_the_mirrored_one() {
    let run = |scene: sim::scene::Scene3d| {
        let r = sim::simulate_3d(&scene).expect("runs");
        assert_eq!(
            r.end_reason,
            sim::result::EndReason::Contact,
            "{:?}",
            r.end_reason
        );
        assert!(
            r.max_volume_error < 1e-5 && r.unconverged_solves == 0,
            "{r:?}"
        );
        r
    };
    let symmetric = run(two_finger_scene(|_| {}));
    let thumb_slower = |v: &mut serde_json::Value| {
        v["hand"]["fingers"][1]["joint_speeds_rad_s"] = serde_json::json!([0.2, 0.0]);
    };
    let asymmetric = run(two_finger_scene(thumb_slower));
    let mirrored = run(two_finger_scene(|v| {
        thumb_slower(v);
        // Across the plane x = 0.205 (the palm's y): the fingers swap sides and speeds.
        let fingers = v["hand"]["fingers"].as_array_mut().expect("fingers");
        for f in fingers.iter_mut() {
            f["base"][1] = serde_json::json!(-f["base"][1].as_f64().unwrap());
            for key in ["joints_deg", "joint_speeds_rad_s"] {
                let a: Vec<f64> = serde_json::from_value(f[key].clone()).unwrap();
                f[key] = serde_json::json!([-a[0], -a[1]]);
            }
        }
    }));
    let norm = |m: [Real; 3]| m.iter().map(|x| x * x).sum::<Real>().sqrt();
    let scale = norm(asymmetric.mean_moment);
    let m = symmetric.mean_moment;
    let (a, b) = (asymmetric.mean_moment, mirrored.mean_moment);
    let mirror_miss = norm([a[0] - b[0], a[1] + b[1], a[2] + b[2]]);
    let msg = format!(
        "symmetric pinch: mean moment {m:?} N m, force {:?} N; asymmetric {a:?}, \
         mirrored {b:?} (miss {mirror_miss:.2e} of {scale:.2e})",
        symmetric.mean_force
    );
    println!("{msg}");
    assert!(scale > 1e-5, "the asymmetric pinch turns the cube: {msg}");
    assert!(norm(m) <= 1e-3 * scale, "{msg}");
    assert!(a[0].abs().max(a[1].abs()) <= 1e-3 * scale, "{msg}");
    assert!(mirror_miss <= 1e-3 * scale, "{msg}");
    let f = symmetric.mean_force;
    assert!(f[0].abs().max(f[2].abs()) <= 1e-3 * f[1].abs(), "{msg}");

    // The surface integral, cell by cell, obeys the same mirrors: the symmetric pinch's moment
    // vanishes, and each cell of the mirrored hand's run carries the mirror image of its
    // mirrored cell's moment. Across x = 0.205 a -x face cell and the +x face's same cell swap;
    // on the faces normal to y and z the column (along x) runs backwards. Measured at 1 cm:
    // symmetric 1.3e-9 of the asymmetric moment's 6.0e-5 N m... (printed below); required as
    // above, 1e-3 of the asymmetric scene's.
    let surface_scale = norm(asymmetric.surface_mean_moment);
    let n = (asymmetric.cell_moments.len() as f64 / 6.0).sqrt().round() as usize;
    assert_eq!(6 * n * n, asymmetric.cell_moments.len());
    let mirror_cell = |c: usize| {
        let (face, row, col) = (c / (n * n), c % (n * n) / n, c % n);
        match face / 2 {
            0 => (face ^ 1) * n * n + n * row + col,
            _ => face * n * n + n * row + (n - 1 - col),
        }
    };
    let cell_scale = asymmetric
        .cell_moments
        .iter()
        .map(|m| norm(*m))
        .fold(0.0, f64::max);
    let cell_miss = (0..6 * n * n)
        .map(|c| {
            let (a, b) = (
                asymmetric.cell_moments[c],
                mirrored.cell_moments[mirror_cell(c)],
            );
            norm([a[0] - b[0], a[1] + b[1], a[2] + b[2]])
        })
        .fold(0.0, f64::max);
    let summed = (0..3).map(|k| asymmetric.cell_moments.iter().map(|m| m[k]).sum::<Real>());
    let summed: Vec<Real> = summed.collect();
    let surface_msg = format!(
        "surface integral: symmetric {:?}, asymmetric {:?} (forcing {a:?}), mirrored {:?}; \
         largest cell {cell_scale:.2e}, worst mirrored cell miss {cell_miss:.2e}; cells sum to \
         {summed:?}",
        symmetric.surface_mean_moment, asymmetric.surface_mean_moment, mirrored.surface_mean_moment
    );
    println!("{surface_msg}");
    assert!(surface_scale > 1e-5, "{surface_msg}");
    assert!(
        norm(symmetric.surface_mean_moment) <= 1e-3 * surface_scale,
        "{surface_msg}"
    );
    assert!(cell_miss <= 1e-3 * cell_scale, "{surface_msg}");
    let sum_miss = norm([
        summed[0] - asymmetric.surface_mean_moment[0],
        summed[1] - asymmetric.surface_mean_moment[1],
        summed[2] - asymmetric.surface_mean_moment[2],
    ]);
    assert!(sum_miss <= 1e-9 * cell_scale, "{surface_msg}");
}

/// A free cube (issue 34 item 1: a 6-DOF rigid body with the added-mass correction) in the
/// two-finger scene above, with the thumb at half the index's speed unless `symmetric`.
fn free_cube(density: Real, symmetric: bool) -> sim::Grid3dResult {
    let scene = two_finger_scene(|v| {
        v["object"]["motion"] = serde_json::json!("free");
        v["object"]["density"] = serde_json::json!(density);
        if !symmetric {
            v["hand"]["fingers"][1]["joint_speeds_rad_s"] = serde_json::json!([0.2, 0.0]);
        }
    });
    sim::simulate_3d(&scene).expect("runs")
}

/// The free cube obeys the scene's mirrors and the held cube's moment, and the limits of its
/// density (issue 34 items 1 and 4). The symmetric pinch only pushes it along the approach; the
/// asymmetric one turns it about the fingers' plane's normal in the sense of the held cube's
/// moment; a cube 100 times the water's density feels the held cube's moment and barely
/// moves; one at a twentieth of it (the added-mass correction's hard case: with the correction
/// taken out, the same run's flow was no longer finite at step 41) turns more than the
/// water-density cube and stays bounded. Measured at 1 cm (every run ends at contact at 0.262
/// s, 25 steps): the symmetric pinch's turn 1.9e-6 degrees against the asymmetric one's
/// 3.47e-3 (5.4e-4 of it), its sideways drift 1.3e-4 of its 37 um along the approach; the
/// asymmetric turn's x and y parts 3.3e-4 of its z; the heavy cube's mean moment 0.26% from
/// the held cube's -1.129e-4 N m, its turn 0.010 of the water-density cube's; the light
/// cube's turn 4.9 times that, its fastest point under 1 mm/s against the fingertips' 80 mm/s.
/// Required: 1e-3 (the mirrors), 1% (the held moment), a tenth of the turn (the heavy cube),
/// twice (the light one), the fingertips' speed. The water-density cube's mean moment is 0.78
/// of the held one's (-8.76e-5 N m): it turns with the water that pushes it.
#[test]
fn a_free_cube_keeps_the_mirrors_and_the_held_moment_and_its_density_limits() {
    let norm = |v: [Real; 3]| v.iter().map(|x| x * x).sum::<Real>().sqrt();
    let held = sim::simulate_3d(&two_finger_scene(|v| {
        v["hand"]["fingers"][1]["joint_speeds_rad_s"] = serde_json::json!([0.2, 0.0]);
    }))
    .expect("runs");
    let runs: Vec<(Real, bool)> =
        vec![(1000.0, true), (1000.0, false), (1e5, false), (50.0, false)];
    let results: Vec<_> = runs.iter().map(|&(d, s)| free_cube(d, s)).collect();
    let body = |k: usize| results[k].free_body.as_ref().expect("a free body");
    let (symmetric, neutral, heavy, light) = (body(0), body(1), body(2), body(3));
    let msg = format!(
        "held mean moment {:?}; symmetric turn {:?} deg, drift {:?} m; water-density turn {:?} \
         (mean moment {:?}); heavy turn {:?} (mean moment {:?}); light turn {:?}, velocity {:?}, \
         angular {:?}",
        held.mean_moment,
        symmetric.rotation_vector_deg,
        symmetric.displacement,
        neutral.rotation_vector_deg,
        results[1].mean_moment,
        heavy.rotation_vector_deg,
        results[2].mean_moment,
        light.rotation_vector_deg,
        light.velocity,
        light.angular_velocity_rad_s
    );
    println!("{msg}");
    assert!(held.free_body.is_none(), "{msg}");
    for r in &results {
        assert_eq!(r.end_reason, sim::result::EndReason::Contact, "{msg}");
        assert!(
            r.max_volume_error < 1e-5 && r.unconverged_solves == 0,
            "{msg}"
        );
    }
    let turn = norm(neutral.rotation_vector_deg);
    assert!(turn > 0.0, "{msg}");
    assert!(norm(symmetric.rotation_vector_deg) <= 1e-3 * turn, "{msg}");
    let d = symmetric.displacement;
    assert!(
        d[1] < 0.0 && d[0].abs().max(d[2].abs()) <= 1e-3 * d[1].abs(),
        "{msg}"
    );
    let r = neutral.rotation_vector_deg;
    assert!(r[0].abs().max(r[1].abs()) <= 1e-3 * r[2].abs(), "{msg}");
    assert!(r[2].signum() == held.mean_moment[2].signum(), "{msg}");
    let held_norm = norm(held.mean_moment);
    let heavy_miss = norm(std::array::from_fn(|k| {
        results[2].mean_moment[k] - held.mean_moment[k]
    }));
    assert!(heavy_miss <= 0.01 * held_norm, "{msg}");
    assert!(norm(heavy.rotation_vector_deg) <= 0.1 * turn, "{msg}");
    assert!(norm(light.rotation_vector_deg) >= 2.0 * turn, "{msg}");
    // The cube's corners are 0.1 * sqrt(3) m from its centre; the fingertips, 0.2 m from their
    // joints, close at 0.4 rad/s.
    let fastest = norm(light.velocity) + norm(light.angular_velocity_rad_s) * 0.1 * 3f64.sqrt();
    assert!(fastest.is_finite() && fastest < 0.4 * 0.2, "{msg}");
}

/// A light free sphere (a tenth of the water's density, radius 6 cm) in a closed 0.4 m tank
/// whose water a uniform body force `g` accelerates (the water alone): the water's pressure
/// gradient pushes the sphere with `-rho_f V g` and its added mass holds it back, so from rest
/// `a = -g rho_f / (rho_s + C_a rho_f)`. Unbounded `C_a = 1/2`; inside a concentric sphere of
/// radius `R`, `C_a = (R^3 + 2 r^3) / (2 (R^3 - r^3))` (Lamb 1932, Hydrodynamics, section 92),
/// and the cube lies between its inscribed and circumscribed spheres (`C_a` 0.508-0.542). The
/// partitioned coupling's first steps lag behind that acceleration (the body starts each step
/// at the last one's), so the reference replays the same coupling, step for step at the run's
/// steps, on an ideal fluid whose reaction is `-C_a rho_f V` times the step's acceleration.
/// Measured after 0.1 s: 0.1369 m/s at 1 cm (10 steps) and 0.1402 at 5 mm (18), against the
/// replayed ideal's 0.1447-0.1512 and 0.1494-0.1568 (0.1558-0.1645 without the lag): from below,
/// 5.4% and 6.2% under the replay's lower end (the band's effective radius, 3.3% too large at
/// 5 mm by the accelerated sphere above, adds about 10% to the added mass). With the forcing driving the body instead, 0.114
/// and 0.120: the forcing reads an accelerating body's added mass high. Required: faster at
/// 5 mm than at 1 cm, below the replayed ideal's upper end, within 10% of its lower end, and
/// no sideways drift (1e-4 of the speed).
#[test]
fn a_light_free_sphere_accelerates_with_its_added_mass() {
    let (g, r, side, rho_s) = (1.0, 0.06, 0.4, 100.0);
    let run = |spacing: Real| {
        let json = serde_json::json!({
            "dimension": 3,
            "tank": { "width": side, "height": side, "depth": side },
            "fluid": { "spacing": spacing, "body_force": [0.0, g, 0.0] },
            "object": { "shape": "sphere", "radius": r, "center": [0.2, 0.2, 0.2],
                        "motion": "free", "density": rho_s },
            "duration_s": 0.1
        });
        let spec = sim::scene::parse_spec3d(&json.to_string()).expect("parses");
        let result =
            sim::simulate_3d(&sim::scene::Scene3d::check(&spec).expect("checks")).expect("runs");
        assert_eq!(result.end_reason, sim::result::EndReason::MaxTime);
        let v = result.free_body.as_ref().expect("free").velocity;
        assert!(
            v[0].abs().max(v[2].abs()) <= 1e-4 * v[1].abs(),
            "sideways: {v:?}"
        );
        let steps: Vec<Real> = std::iter::once(0.0)
            .chain(result.history.iter().map(|h| h.time_s))
            .collect::<Vec<_>>()
            .windows(2)
            .map(|w| w[1] - w[0])
            .collect();
        (-v[1], steps)
    };
    let volume = 4.0 / 3.0 * PI * r * r * r;
    let (m, m_a, buoyant) = (rho_s * volume, 1000.0 * volume, 1000.0 * volume * g);
    // The coupling on an ideal fluid: the step's load `rho_f V g - C_a rho_f V a_step`, the
    // body's acceleration over the step being the one the last kick gave.
    let replayed = |c_a: Real, steps: &[Real]| {
        let (mut v, mut last) = (0.0, 0.0);
        for dt in steps {
            let force = buoyant - c_a * 1000.0 * volume * last;
            last = (force + m_a * last) / (m + m_a);
            v += last * dt;
        }
        v
    };
    let c_a = |big: Real| (big.powi(3) + 2.0 * r.powi(3)) / (2.0 * (big.powi(3) - r.powi(3)));
    let (inscribed, circumscribed) = (c_a(0.5 * side), c_a(0.5 * side * 3f64.sqrt()));
    let ((coarse, coarse_steps), (fine, fine_steps)) = (run(0.01), run(0.005));
    let bounds = |steps: &[Real]| (replayed(inscribed, steps), replayed(circumscribed, steps));
    let ((lo_c, hi_c), (lo, hi)) = (bounds(&coarse_steps), bounds(&fine_steps));
    println!(
        "light sphere after 0.1 s: {coarse:.4} m/s at 1 cm (replayed ideal {lo_c:.4}-{hi_c:.4}), \
         {fine:.4} at 5 mm ({lo:.4}-{hi:.4}); C_a {inscribed:.4}-{circumscribed:.4}"
    );
    assert!(coarse < fine && fine < hi, "{coarse} {fine} {hi}");
    assert!(fine >= 0.9 * lo, "{fine} vs {lo}");
}

/// The pinch example over the cube at its 1 cm cell, shortened to its first 0.04 s.
fn short_pinch() -> sim::scene::Scene3dSpec {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let text =
        std::fs::read_to_string(root.join("examples/scenes/cube_pinch_3d.json")).expect("example");
    let mut v: serde_json::Value = serde_json::from_str(&text).expect("JSON");
    v["duration_s"] = serde_json::json!(0.04);
    sim::scene::parse_spec3d(&v.to_string()).expect("parses")
}

/// Serial and parallel 3D runs give the same numbers bit for bit (issue 34 item 2). The pinch
/// example's 216,000 cells take the conjugate gradients' parallel dot products (above 131,072
/// cells) as well as the parallel convection and sampling.
#[test]
fn serial_and_parallel_3d_runs_agree_bit_for_bit() {
    let scene = sim::scene::Scene3d::check(&short_pinch()).expect("checks");
    let go = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool")
            .install(|| sim::simulate_3d(&scene).expect("runs"))
    };
    let (a, b) = (go(1), go(2));
    assert!(a.steps >= 4, "{} steps", a.steps);
    assert_eq!(a.history, b.history);
    assert_eq!(a.mean_moment, b.mean_moment);
}

/// The grid shifted under a scene (the placement study, `preshape study placement`) moves
/// the cells and not the scene: a whole cell's shift is the same grid again, bit for bit (a
/// scene moved by a whole cell would change the hand's distances to the walls), and half a
/// cell's is a different grid under the same physics, which moves the moment by a little
/// (measured 0.4.14 on the pinch example shortened to 0.04 s at 1 cm: mean M_z -1.313e-4 and
/// -1.430e-4 N m, 8.9% apart; required: the two differ, and by under a third, the order of the
/// half ranges `preshape study placement` measures).
#[test]
fn a_grid_shifted_by_a_whole_cell_is_the_same_grid() {
    let spec = short_pinch();
    let shifted = |shift: Real| {
        let mut scene = sim::scene::Scene3d::check(&spec).expect("checks");
        scene.grid_shift = [shift; 3];
        sim::simulate_3d(&scene).expect("runs")
    };
    let (unshifted, whole, half) = (shifted(0.0), shifted(1.0), shifted(0.5));
    assert_eq!(unshifted.history, whole.history);
    assert_eq!(unshifted.mean_moment, whole.mean_moment);
    let (a, b) = (unshifted.mean_moment[2], half.mean_moment[2]);
    eprintln!("mean M_z unshifted {a:e}, shifted by half a cell {b:e} N m");
    assert!(a != b && a.is_finite() && b.is_finite(), "{a} vs {b}");
    assert!(((a - b) / a).abs() < 1.0 / 3.0, "{a} vs {b}");
}

/// A fixed sphere in a 3D channel (a study, not run by the suite: `cargo test --release --test
/// grid3d_validation -- --ignored --nocapture`): uniform inflow `U` along x, a convective
/// outflow, the sides periodic (a square array of spheres: with no-slip side walls the walls'
/// boundary layers sped the core up and C_D came out 1.63 at 12 cells per diameter), Re = U D /
/// nu = 100. Johnson & Patel (1999) give C_D = 1.087 unbounded. Prints the drag coefficient from
/// the forcing, averaged over the last quarter of the run, with the blockage (the sphere's
/// frontal area over the array's cell).
#[test]
#[ignore]
fn study_sphere_drag_at_re_100() {
    let (d, u, rho) = (0.1, 0.1, 1000.0);
    let nu = u * d / 100.0;
    let cells_per_diameter: usize = std::env::var("SPHERE_CELLS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(16);
    let h = d / cells_per_diameter as Real;
    let size = [1.0, 0.5, 0.5];
    let l = Layout::<3>::over(size, h);
    let inflow = vec![u; l.n[1] * l.n[2]];
    let bc = Boundaries {
        inflow: Some(inflow),
        periodic: [false, true, true],
        ..Boundaries::closed()
    };
    let mut f = Flow3::new(l, bc, nu, rho);
    f.relaxation_time = Some(sim::grid::relaxation_time(h, u));
    for_each_index([0; 3], l.faces(0).map(|n| n as isize), |p| {
        f.vel.c[0].put(p, u)
    });
    let centre = [0.3, 0.25, 0.25];
    struct Fixed([Real; 3], Real);
    impl sim::grid::Solids<3> for Fixed {
        fn sample(&self, x: [Real; 3]) -> sim::grid::SolidSample<3> {
            let d2: Real = (0..3).map(|a| (x[a] - self.0[a]).powi(2)).sum();
            sim::grid::SolidSample {
                distance: d2.sqrt() - self.1,
                velocity: [0.0; 3],
                owner: sim::grid::Owner::Object,
            }
        }
    }
    let eps = sim::grid::smoothing_half_width(&l);
    f.solids = sim::grid::FaceSolids::sample(&l, &Fixed(centre, 0.5 * d), eps);
    let t_end: Real = std::env::var("SPHERE_TIME")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(15.0);
    let (mut t, mut k) = (0.0, 0);
    let q = 0.5 * rho * u * u * PI * 0.25 * d * d;
    let mut drag = Vec::new();
    let started = std::time::Instant::now();
    while t < t_end {
        let dt = 0.5 * h / f.vel.max_centre_speed(&l).max(u);
        let rep = f.step(dt);
        t += dt;
        k += 1;
        assert!(rep.poisson.iter().all(|p| p.converged), "{rep:?}");
        let c = sim::units::Vec3::from_array(centre);
        let (force, _) =
            sim::grid::loads::forcing_load_3d(&f, sim::grid::Owner::Object, c, dt, |_| {
                sim::units::Vec3::ZERO
            });
        drag.push(force.x / q);
        if k % 50 == 0 {
            println!("t = {t:.2} s: C_D {:.4}", force.x / q);
        }
    }
    let steps = drag.len();
    let tail = &drag[3 * steps / 4..];
    let cd = tail.iter().sum::<Real>() / tail.len() as Real;
    let blockage = PI * 0.25 * d * d / (size[1] * size[2]);
    println!(
        "sphere at Re 100, {cells_per_diameter} cells per diameter, {:?} cells, {steps} steps to \
         {t_end} s in {:.0} s: C_D {cd:.4} (Johnson & Patel 1.087), blockage {:.1}%",
        l.n,
        started.elapsed().as_secs_f64(),
        100.0 * blockage
    );
    assert!(cd.is_finite());
}

/// The error a 3D result reports (`preset_error`, since 0.4.8) is the committed 3D study's, not
/// a copy that drifts from it: at each cell the study ran at CFL 0.5 with its placements, the
/// largest error over both scenes (the pinch and the five-finger hand), each as given and with
/// its three placements (the mean moment's and the last step's), against its scene's estimate,
/// to the constants' four decimals, with the larger estimate's uncertainty; every preset's cell is one of them, and a cell or CFL number the
/// study did not run has no error. Rerunning the study and forgetting the constants fails here.
#[test]
fn every_3d_error_is_the_one_its_study_measured() {
    use sim::scene::measured3d::{
        grid_3d_measured_cells, grid_3d_measured_error, preset_spacing_3d, GRID_3D_MEASURED_CFL,
        GRID_3D_STUDY,
    };
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let study = root.join(GRID_3D_STUDY);
    assert!(study.exists(), "{} committed", study.display());
    let json =
        std::fs::read_to_string(study.with_file_name("convergence.json")).expect("study JSON");
    let reports: serde_json::Value = serde_json::from_str(&json).expect("JSON");
    let scenes = ["cube_pinch_3d (M_z)", "cube_five_finger_3d (M_z)"];
    let reports: Vec<&serde_json::Value> = scenes
        .iter()
        .map(|name| {
            reports
                .as_array()
                .expect("reports")
                .iter()
                .find(|r| r["scene"] == *name)
                .unwrap_or_else(|| panic!("{name}'s study"))
        })
        .collect();
    let num = |v: &serde_json::Value| v.as_f64().expect("number");
    let uncertainty = reports
        .iter()
        .map(|r| num(&r["estimate"]["uncertainty"]) / num(&r["estimate"]["value"]).abs())
        .fold(0.0, f64::max);
    let cells: Vec<f64> = grid_3d_measured_cells().collect();
    assert!(cells.len() >= 3);
    for &cell in &cells {
        let rows: Vec<&serde_json::Value> = reports
            .iter()
            .flat_map(|report| report["rows"].as_array().expect("rows"))
            .filter(|r| {
                (num(&r["spacing"]) - cell).abs() < 1e-9 && (num(&r["cfl"]) - 0.5).abs() < 1e-9
            })
            .collect();
        assert_eq!(
            rows.len(),
            8,
            "cell {cell}: each scene and its three placements"
        );
        let worst = |key: &str| rows.iter().map(|r| num(&r[key])).fold(0.0, f64::max);
        let e = grid_3d_measured_error(cell, GRID_3D_MEASURED_CFL).expect("measured");
        println!(
            "{cell}: study {:.4} / {:.4}, reported {} / {}",
            worst("rel_error"),
            worst("rel_error_end"),
            e.mean_moment_rel_error,
            e.moment_z_rel_error
        );
        assert!(
            (e.mean_moment_rel_error - worst("rel_error")).abs() <= 5e-5,
            "{cell}"
        );
        assert!(
            (e.moment_z_rel_error - worst("rel_error_end")).abs() <= 5e-5,
            "{cell}"
        );
        let u = e.reference_uncertainty.expect("an uncertainty");
        assert!((u - uncertainty).abs() <= 5e-5, "{u} against {uncertainty}");
        assert_eq!(e.source, GRID_3D_STUDY);
    }
    for p in sim::scene::Preset::ALL {
        assert!(cells.contains(&preset_spacing_3d(p)), "{p:?}");
    }
    assert!(grid_3d_measured_error(0.009, 0.5).is_none());
    assert!(grid_3d_measured_error(0.01, 0.25).is_none());
}

/// A hard case for the first-order blend: both example hands closing until they are 1 mm from
/// the cube at 1 cm cells, a tenth of a cell, so the fingers' bands and the cube's overlap and
/// a band face's neighbours belong to a solid of another velocity. Measured (0.4.15): contact at
/// 0.788 s after 35 steps for both, every solve converged, the largest volume error per step
/// 6.6e-8 and 5.3e-8, the last step's moment 1.05 and 0.91 of the mean. Required: contact
/// reached, every load finite, no unconverged solve, volume errors under 1e-6 per step, and
/// the last step's moment within three times the mean's size.
#[test]
fn hands_closing_to_a_tenth_of_a_cell_from_the_cube_stay_bounded() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    for name in ["cube_pinch_3d", "cube_five_finger_3d"] {
        let path = root.join(format!("examples/scenes/{name}.json"));
        let mut v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(path).expect("example")).expect("JSON");
        v["contact_gap_m"] = serde_json::json!(0.001);
        let spec = sim::scene::parse_spec3d(&v.to_string()).expect("parses");
        let scene = sim::scene::Scene3d::check(&spec).expect("checks");
        let r = sim::simulate_3d(&scene).expect("runs");
        let (mean, last) = (r.mean_moment[2], r.moment[2]);
        println!(
            "{name}: {:?} at {:.3} s after {} steps, volume error {:.2e}, last moment {:.2} of the mean",
            r.end_reason,
            r.sim_time_s,
            r.steps,
            r.max_volume_error,
            last / mean
        );
        assert_eq!(r.end_reason, sim::result::EndReason::Contact, "{name}");
        assert!(
            r.history
                .iter()
                .all(|s| s.force.iter().chain(&s.moment).all(|x| x.is_finite())),
            "{name}"
        );
        assert_eq!(r.unconverged_solves, 0, "{name}");
        assert!(r.max_volume_error < 1e-6, "{name}: {}", r.max_volume_error);
        assert!(
            last.abs() <= 3.0 * mean.abs(),
            "{name}: {last} against {mean}"
        );
    }
}
