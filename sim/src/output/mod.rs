//! What people look at: pictures (particles coloured by speed, the moment over time, the
//! per-cell moments), ParaView-readable VTK particle frames, and the scene's outline as
//! polygons for drawing it elsewhere; a 3D scene's bodies as ParaView surfaces ([`geometry3d`])
//! and its flow as image data ([`flow3d`]), and its pictures ([`pictures3d`]).

mod axes;
pub mod flow3d;
mod frames;
pub mod geometry3d;
mod outline;
mod pictures;
pub mod pictures3d;

pub use frames::{write_vtk, FrameWriter};
pub use geometry3d::{scene_outline_3d, Face3d, SceneOutline3d};
pub use outline::{scene_outline, SceneOutline};
pub use pictures::{
    draw_comparison, draw_convergence, draw_particles_in, draw_state, draw_study, register_font,
    write_pictures, Field,
};
