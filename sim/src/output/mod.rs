//! What people look at: pictures (particles coloured by speed, the moment over time, the
//! per-cell moments) and ParaView-readable VTK particle frames.

mod axes;
mod frames;
mod pictures;

pub use frames::{write_vtk, FrameWriter};
pub use pictures::{
    draw_comparison, draw_particles_in, draw_study, register_font, write_pictures, Field,
};
