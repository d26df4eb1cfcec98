//! Solid bodies as "solidified fluid" particles (thesis sections 6.3-6.3.1): the tank walls, the
//! object and the hand, each particle remembering the body frame it is fixed in so that its
//! position, velocity and acceleration follow the body's motion exactly.

use crate::geometry::{box_sdf, lattice_box, sample_disc, Sample};
use crate::hand::{link_frames, Hand, LinkState, LINK_COUNT};
use crate::scene::{Object, Tank};
use crate::units::{Frame, Real, Vec2};
use std::ops::Range;

/// Structure-of-arrays of every solid particle: walls first, then the object, then the hand.
#[derive(Debug, Clone, Default)]
pub struct Solids {
    pub pos: Vec<Vec2>,
    pub vel: Vec<Vec2>,
    pub acc: Vec<Vec2>,
    /// Area each particle stands for (m^2 per metre).
    pub volume: Vec<Real>,
    /// Force the fluid exerts on the particle (N/m), refreshed every step.
    pub force: Vec<Vec2>,
    /// Position in its body's frame.
    pub local: Vec<Vec2>,
    /// Hand link a hand particle is fixed to; 0 for others.
    pub link: Vec<u8>,
    /// Object surface cell an object particle belongs to; 0 for others.
    pub cell: Vec<u32>,
    pub walls: Range<usize>,
    pub object: Range<usize>,
    pub hand: Range<usize>,
}

impl Solids {
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }

    fn push(&mut self, pos: Vec2, s: Sample, link: u8, cell: u32) {
        self.pos.push(pos);
        self.vel.push(Vec2::ZERO);
        self.acc.push(Vec2::ZERO);
        self.volume.push(s.volume);
        self.force.push(Vec2::ZERO);
        self.local.push(s.local);
        self.link.push(link);
        self.cell.push(cell);
    }

    /// Builds every solid particle. `lattice` is the fluid lattice spacing per axis; walls
    /// continue it outwards for `layers` layers so that they meet the fluid without a gap.
    pub fn build(
        tank: &Tank,
        lattice: Vec2,
        layers: usize,
        object: Option<&Object>,
        hand: Option<&Hand>,
        spacing: Real,
        depth: Real,
    ) -> Solids {
        let mut s = Solids::default();
        let nx = (tank.width / lattice.x).round() as i64;
        let ny = (tank.height / lattice.y).round() as i64;
        let l = layers as i64;
        // A periodic tank has only its floor and lid, spanning exactly one period.
        let side = if tank.periodic_x { 0 } else { l };
        for j in -l..ny + l {
            for i in -side..nx + side {
                if (0..nx).contains(&i) && (0..ny).contains(&j) {
                    continue;
                }
                let p = Vec2::new((i as Real + 0.5) * lattice.x, (j as Real + 0.5) * lattice.y);
                let sample = Sample {
                    local: p,
                    volume: lattice.x * lattice.y,
                };
                s.push(p, sample, 0, 0);
            }
        }
        s.walls = 0..s.len();
        if let Some(o) = object {
            for sample in o.shape.sample(spacing, depth) {
                let cell = o.shape.surface_cell(sample.local) as u32;
                s.push(o.to_world(sample.local), sample, 0, cell);
            }
        }
        s.object = s.walls.end..s.len();
        if let Some(h) = hand {
            let links = h.links_at(0.0);
            for (link, sample) in hand_samples(h, spacing) {
                s.push(links[link].position(sample.local), sample, link as u8, 0);
            }
        }
        s.hand = s.object.end..s.len();
        if let Some(h) = hand {
            s.move_hand(&h.links_at(0.0));
        }
        s
    }

    /// Places the hand's particles for the link states of this instant.
    pub fn move_hand(&mut self, links: &[LinkState; LINK_COUNT]) {
        for i in self.hand.clone() {
            let l = &links[self.link[i] as usize];
            self.pos[i] = l.position(self.local[i]);
            self.vel[i] = l.velocity_at(self.local[i]);
            self.acc[i] = l.acceleration_at(self.local[i]);
        }
    }
}

/// Signed distance from a world point to the hand whose links are at `links` (m).
pub fn hand_sdf(hand: &Hand, links: &[LinkState; LINK_COUNT], p: Vec2) -> Real {
    hand_sdf_link(hand, &link_frames(links), p).0
}

/// The signed distance to the hand and the link whose part (bar or fillet) is nearest, for the
/// links' frames (`link_frames`, computed once per pose).
pub fn hand_sdf_link(hand: &Hand, frames: &[Frame; LINK_COUNT], p: Vec2) -> (Real, usize) {
    let mut best = (Real::INFINITY, 0);
    for (link, c, h) in hand.bars() {
        let d = box_sdf(frames[link].to_local(p), c, h);
        if d < best.0 {
            best = (d, link);
        }
    }
    for (link, other) in Hand::fillets() {
        let d = hand.fillet_sdf(frames, link, other, p);
        if d < best.0 {
            best = (d, link);
        }
    }
    best
}

/// The hand's particles as `(link, sample)`: each bar on its own lattice with layers across
/// its thickness, then the hinge fillets, never placing a particle inside a part already
/// filled.
fn hand_samples(hand: &Hand, dx: Real) -> Vec<(usize, Sample)> {
    let links = hand.links_at(0.0);
    let frames = link_frames(&links);
    let bars = hand.bars();
    let inside_bar = |world: Vec2, upto: usize| {
        bars[..upto]
            .iter()
            .any(|(link, c, h)| box_sdf(frames[*link].to_local(world), *c, *h) < 0.0)
    };
    let mut out = Vec::new();
    for (k, (link, c, h)) in bars.iter().enumerate() {
        for s in lattice_box(*c, *h, dx) {
            if !inside_bar(links[*link].position(s.local), k) {
                out.push((*link, s));
            }
        }
    }
    for (link, other) in Hand::fillets() {
        for s in sample_disc(Vec2::ZERO, hand.thickness, dx, hand.thickness) {
            let w = links[link].position(s.local);
            if hand.fillet_sdf(&frames, link, other, w) < 0.0 && !inside_bar(w, bars.len()) {
                out.push((link, s));
            }
        }
    }
    out
}

