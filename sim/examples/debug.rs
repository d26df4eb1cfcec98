use sim::scene;
use sim::Simulation;
fn main() {
    let json = std::fs::read_to_string(
        std::env::args()
            .nth(1)
            .unwrap_or("examples/scenes/pinch_centered.json".into()),
    )
    .unwrap();
    let sc = scene::parse(&json).unwrap();
    let mut s = Simulation::new(sc).unwrap();
    let rho0 = 1000.0;
    while s.end_reason().is_none() {
        s.step().unwrap();
        if s.steps() % 40 == 0 {
            let f = s.fluid();
            let (mut dev, mut at, mut vmax) = (0.0f64, sim::units::Vec2::ZERO, 0.0f64);
            for i in 0..f.len() {
                let d = (f.rho[i] - rho0).abs() / rho0;
                if d > dev {
                    dev = d;
                    at = f.pos[i];
                }
                vmax = vmax.max(f.vel[i].length());
            }
            let l = s.history().loads.last().unwrap();
            println!(
                "t={:.4} dev={:.4} at=({:.3},{:.3}) vmax={:.3} M={:.5} F=({:.4},{:.4}) {}",
                s.time(),
                dev,
                at.x,
                at.y,
                vmax,
                l.moment,
                l.force.x,
                l.force.y,
                0
            );
        }
    }
    let r = s.run(|_| {}).unwrap();
    std::fs::create_dir_all("/tmp/dbg").unwrap();
    sim::output::write_pictures(std::path::Path::new("/tmp/dbg"), &s, &r).unwrap();
    sim::output::draw_particles_in(
        std::path::Path::new("/tmp/dbg/zoom_p.png"),
        &s,
        sim::output::Field::Pressure,
        (0.3, 0.4),
        (0.75, 0.8),
    )
    .unwrap();
    sim::output::draw_particles_in(
        std::path::Path::new("/tmp/dbg/zoom_v.png"),
        &s,
        sim::output::Field::Speed,
        (0.3, 0.4),
        (0.75, 0.8),
    )
    .unwrap();
}
