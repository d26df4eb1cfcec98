use sim::grid::*;
fn main() {
    let json = std::fs::read_to_string(std::env::args().nth(1).unwrap().as_str()).unwrap();
    let mut spec = sim::scene::parse_spec(&json).unwrap();
    spec.numerics.method = sim::scene::Method::Grid;
    spec.fluid.spacing = std::env::args().nth(2).unwrap().parse().unwrap();
    let sc = sim::Scene::check(&spec).unwrap();
    let mut s = GridSimulation::new(sc).unwrap();
    use sim::Solver;
    for k in 0..30 {
        let before = s.flow().vel.max_speed(&s.flow().layout);
        let r = s.step();
        let rep = s.last_report();
        let f = s.flow();
        println!(
            "{k} t {:.4} vmax {:.3e} -> {:?} div {:.3e} {:?}",
            s.time(),
            before,
            where_max(f),
            f.max_divergence(),
            r.err()
        );
        let _ = rep;
    }
}
#[allow(dead_code)]
fn where_max(f: &Flow) -> (f64, sim::units::Vec2) {
    let l = f.layout;
    let mut best = (0.0, sim::units::Vec2::ZERO);
    for j in 0..l.ny {
        for i in 0..l.nx {
            let v = f.vel.at_centre(i, j).length();
            if v > best.0 {
                best = (v, l.cell_centre(i, j));
            }
        }
    }
    best
}
