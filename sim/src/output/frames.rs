//! ParaView-readable frames: one legacy-VTK file per frame (`frame_NNNN.vtk`; SPH writes
//! polydata points with velocity, gauge pressure, density and a `kind` tag 0 fluid, 1 wall, 2
//! object, 3 hand; the grid writes structured points with the same fields per cell) and a
//! `frames.pvd` collection that gives ParaView the time of each.
//!
//! The legacy format is a few lines of ASCII; writing it directly avoids a dependency for
//! something this small.

use crate::units::Real;
use crate::{Simulation, Solver};
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::PathBuf;

/// Writes `count` frames evenly spaced in time over the run, the last one at its end.
pub struct FrameWriter {
    dir: PathBuf,
    interval: Real,
    next_time: Real,
    written: Vec<(Real, String)>,
    count: usize,
}

impl FrameWriter {
    /// Frames go to `dir`. The run's end is predicted from the hand's exact kinematics (the
    /// object is fixed), so frames cover the run even when contact ends it early.
    pub fn new(dir: PathBuf, count: usize, sim: &dyn Solver) -> std::io::Result<Self> {
        if count > 0 {
            std::fs::create_dir_all(&dir)?;
        }
        let end = sim.predicted_end_time();
        let interval = if count > 1 {
            end / (count - 1) as Real
        } else {
            end
        };
        Ok(Self {
            dir,
            interval,
            next_time: 0.0,
            written: Vec::new(),
            count,
        })
    }

    /// Writes a frame if one is due at the simulation's current time.
    pub fn observe(&mut self, sim: &dyn Solver) -> std::io::Result<()> {
        if self.written.len() + 1 < self.count && sim.time() >= self.next_time {
            self.write(sim)?;
            self.next_time += self.interval;
        }
        Ok(())
    }

    /// Writes the final frame and the `.pvd` collection.
    pub fn finish(&mut self, sim: &dyn Solver) -> std::io::Result<()> {
        if self.count == 0 {
            return Ok(());
        }
        self.write(sim)?;
        let mut pvd = String::from(
            "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n",
        );
        for (t, name) in &self.written {
            let _ = writeln!(pvd, "  <DataSet timestep=\"{t}\" file=\"{name}\"/>");
        }
        pvd.push_str("</Collection>\n</VTKFile>\n");
        std::fs::write(self.dir.join("frames.pvd"), pvd)
    }

    fn write(&mut self, sim: &dyn Solver) -> std::io::Result<()> {
        let name = format!("frame_{:04}.vtk", self.written.len());
        let file = std::fs::File::create(self.dir.join(&name))?;
        let mut w = std::io::BufWriter::new(file);
        sim.write_vtk(&mut w)?;
        w.flush()?;
        self.written.push((sim.time(), name));
        Ok(())
    }
}

/// Writes every particle of the simulation's current state as legacy VTK polydata.
pub fn write_vtk(w: &mut dyn std::io::Write, sim: &Simulation) -> std::io::Result<()> {
    let f = sim.fluid();
    let s = sim.solids();
    let n = f.len() + s.len();
    let pb = sim.params().eos.background;
    writeln!(w, "# vtk DataFile Version 3.0")?;
    writeln!(w, "preshape particles t={}", sim.time())?;
    writeln!(w, "ASCII\nDATASET POLYDATA\nPOINTS {n} double")?;
    for p in f.pos.iter().chain(&s.pos) {
        writeln!(w, "{} {} 0", p.x, p.y)?;
    }
    writeln!(w, "VERTICES {n} {}", 2 * n)?;
    for i in 0..n {
        writeln!(w, "1 {i}")?;
    }
    writeln!(w, "POINT_DATA {n}\nVECTORS velocity double")?;
    for v in f.vel.iter().chain(&s.vel) {
        writeln!(w, "{} {} 0", v.x, v.y)?;
    }
    let scalars = |w: &mut dyn std::io::Write,
                   name: &str,
                   fluid: &mut dyn Iterator<Item = Real>,
                   solid: Real|
     -> std::io::Result<()> {
        writeln!(w, "SCALARS {name} double 1\nLOOKUP_TABLE default")?;
        for x in fluid {
            writeln!(w, "{x}")?;
        }
        for _ in 0..s.len() {
            writeln!(w, "{solid}")?;
        }
        Ok(())
    };
    scalars(w, "pressure", &mut f.pressure.iter().map(|p| p - pb), 0.0)?;
    scalars(
        w,
        "density",
        &mut f.rho.iter().copied(),
        sim.params().eos.rho0,
    )?;
    writeln!(w, "SCALARS kind int 1\nLOOKUP_TABLE default")?;
    for _ in 0..f.len() {
        writeln!(w, "0")?;
    }
    for i in 0..s.len() {
        let kind = if s.walls.contains(&i) {
            1
        } else if s.object.contains(&i) {
            2
        } else {
            3
        };
        writeln!(w, "{kind}")?;
    }
    Ok(())
}
