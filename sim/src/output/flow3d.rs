//! A 3D run's flow as ParaView image data (legacy VTK `STRUCTURED_POINTS`, issue 34 item 8):
//! per cell, the velocity at its centre, the pressure and the signed distance to the nearest
//! solid (the solids' level set: its zero contour is the bodies' surface), in binary
//! big-endian single precision as the legacy format wants, so that 1.7 M cells take 34 MB.

use crate::Flow3dSnapshot;
use std::io::Write;

/// Writes `flow` as one legacy VTK file.
pub fn write_flow_vtk(w: &mut dyn Write, flow: &Flow3dSnapshot) -> std::io::Result<()> {
    let [nx, ny, nz] = flow.cells;
    let cells = nx * ny * nz;
    writeln!(w, "# vtk DataFile Version 3.0")?;
    writeln!(w, "preshape 3D flow at t = {} s", flow.time_s)?;
    writeln!(w, "BINARY\nDATASET STRUCTURED_POINTS")?;
    writeln!(w, "DIMENSIONS {} {} {}", nx + 1, ny + 1, nz + 1)?;
    let [ox, oy, oz] = flow.origin;
    writeln!(w, "ORIGIN {ox} {oy} {oz}")?;
    let [hx, hy, hz] = flow.spacing;
    writeln!(w, "SPACING {hx} {hy} {hz}")?;
    writeln!(w, "CELL_DATA {cells}")?;
    let floats =
        |w: &mut dyn Write, values: &mut dyn Iterator<Item = f64>| -> std::io::Result<()> {
            let bytes: Vec<u8> = values.flat_map(|v| (v as f32).to_be_bytes()).collect();
            w.write_all(&bytes)?;
            writeln!(w)
        };
    writeln!(w, "VECTORS velocity float")?;
    floats(w, &mut flow.velocity.iter().flatten().copied())?;
    writeln!(w, "SCALARS pressure float 1\nLOOKUP_TABLE default")?;
    floats(w, &mut flow.pressure.iter().copied())?;
    writeln!(w, "SCALARS solid_distance float 1\nLOOKUP_TABLE default")?;
    floats(w, &mut flow.solid_distance.iter().copied())
}
