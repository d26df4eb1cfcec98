//! A uniform body acceleration on the water (`fluid.body_force`), the stand-in for the mean
//! pressure gradient that drives a periodic channel flow (plane Poiseuille flow; Morris, Fox &
//! Zhu 1997, section 5.1).

use super::{Effect, World};
use crate::units::Vec2;
use rayon::prelude::*;

pub struct BodyForce {
    acceleration: Vec2,
}

impl BodyForce {
    pub fn new(acceleration: Vec2) -> Self {
        Self { acceleration }
    }
}

impl Effect for BodyForce {
    fn name(&self) -> &'static str {
        "body_force"
    }

    fn accelerate_fluid(&mut self, w: &mut World) {
        let a = self.acceleration;
        w.fluid.acc.par_iter_mut().for_each(|x| *x += a);
    }
}
