//! Solid bodies as "solidified fluid" particles (thesis sections 6.3-6.3.1): the tank walls, the
//! object and the hand, each particle remembering the body frame it is fixed in so that its
//! position, velocity and acceleration follow the body's motion exactly.

use crate::geometry::{box_sdf, lattice_box, lattice_cell, sample_disc, Sample};
use crate::hand::{link_frames, Hand, LinkState, LINK_COUNT};
use crate::scene::{Object, Tank};
use crate::units::{Real, Vec2};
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

/// The hand's particles as `(link, sample)`: each bar on its own lattice with layers across
/// its thickness, then the hinge fillets, never placing a particle inside a part already
/// filled. A bar's lattice cell that lies partly in the bars before it keeps a particle for
/// the rest ([`outside_part`]): where two bars meet at an angle the cell's centre may fall in
/// the earlier bar while part of the cell does not, and dropping the whole cell left a hole
/// (1.4 spacings between solid particles at the inner corner of a hinge of a finger one spacing
/// thick, which the fluid entered once particle shifting was bounded; 0.4.2).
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
        let size = lattice_cell(*h, dx);
        for s in lattice_box(*c, *h, dx) {
            let earlier = |local: Vec2| inside_bar(links[*link].position(local), k);
            if let Some(s) = outside_part(s, size, earlier) {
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

/// Points per side of the grid that measures how much of a lattice cell lies outside.
const CELL_PROBES: usize = 4;

/// The part of a lattice sample's cell (of size `size`, centred on the sample) that `inside`
/// does not claim, measured on a 4 x 4 grid of points: the whole sample when no point is
/// claimed, none when every point is, and otherwise a sample at the free points' centroid with
/// their share of the cell's area.
fn outside_part(s: Sample, size: Vec2, inside: impl Fn(Vec2) -> bool) -> Option<Sample> {
    let n = CELL_PROBES;
    let (mut free, mut centroid) = (0, Vec2::ZERO);
    for a in 0..n {
        for b in 0..n {
            let step = |k: usize| (k as Real + 0.5) / n as Real - 0.5;
            let p = s.local + Vec2::new(step(a) * size.x, step(b) * size.y);
            if !inside(p) {
                free += 1;
                centroid += p;
            }
        }
    }
    match free {
        0 => None,
        f if f == n * n => Some(s),
        f => Some(Sample {
            local: centroid / f as Real,
            volume: s.volume * f as Real / (n * n) as Real,
        }),
    }
}


#[cfg(test)]
mod tests {
    use super::*;
    use crate::hand::hand_sdf;
    use crate::scene::{parse_spec, Scene, EXAMPLE_SCENE_JSON};

    /// The hand of the example scene with fingers `thickness` thick, sampled at spacing `dx`:
    /// the largest distance from a point inside its outline to its nearest particle, and the
    /// particles' total area against the outline's (both measured on a fine grid of points).
    fn sampling(thickness: Real, dx: Real) -> (Real, Real) {
        let mut spec = parse_spec(EXAMPLE_SCENE_JSON).expect("example");
        spec.preset = None;
        spec.fluid.spacing = dx;
        spec.hand.as_mut().expect("hand").thickness = thickness;
        let hand = Scene::check(&spec).expect("valid").hand.expect("hand");
        let links = hand.links_at(0.0);
        let samples: Vec<(Vec2, Real)> = hand_samples(&hand, dx)
            .into_iter()
            .map(|(link, s)| (links[link].position(s.local), s.volume))
            .collect();
        let fine = dx / 10.0;
        let (mut worst, mut inside): (Real, usize) = (0.0, 0);
        for i in 0..(1.0 / fine) as usize {
            for j in 0..(1.0 / fine) as usize {
                let p = Vec2::new((i as Real + 0.5) * fine, (j as Real + 0.5) * fine);
                if hand_sdf(&hand, &links, p) < 0.0 {
                    inside += 1;
                    let near = samples
                        .iter()
                        .map(|(q, _)| (*q - p).length())
                        .fold(Real::INFINITY, Real::min);
                    worst = worst.max(near);
                }
            }
        }
        let area = inside as Real * fine * fine;
        let sampled: Real = samples.iter().map(|(_, v)| v).sum();
        (worst / dx, sampled / area)
    }

    /// Where two bars meet at a hinge, no part of the hand is left without a particle: a cell
    /// partly inside the earlier bar keeps a particle for its outside part. Fingers one spacing
    /// thick (the thinnest accepted) and the example's 2 spacings: every point inside the
    /// outline lies within 0.8 spacings of a particle (a lattice's own corner is 0.71 away;
    /// dropping the whole cell, as until 0.4.1, left points 0.91 away and 1.3% of the area
    /// unsampled), and the particles' area matches the outline's within 3% (measured 1.3% and
    /// 1.6% over).
    #[test]
    fn the_hand_is_sampled_without_holes_at_its_hinges() {
        for (thickness, dx) in [(0.015, 0.015), (0.03, 0.015)] {
            let (worst, area) = sampling(thickness, dx);
            println!("thickness {thickness}, dx {dx}: farthest point {worst:.3} dx, area ratio {area:.4}");
            assert!(worst < 0.8, "a point {worst} spacings from any particle");
            assert!((area - 1.0).abs() < 0.03, "sampled area {area} of the outline's");
        }
    }
}
