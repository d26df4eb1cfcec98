use crate::Simulation;
use std::path::PathBuf;
pub struct FrameWriter;
impl FrameWriter {
    pub fn new(_d: PathBuf, _n: usize, _s: &Simulation) -> std::io::Result<Self> { Ok(Self) }
    pub fn observe(&mut self, _s: &Simulation) -> std::io::Result<()> { Ok(()) }
    pub fn finish(&mut self, _s: &Simulation) -> std::io::Result<()> { Ok(()) }
}
