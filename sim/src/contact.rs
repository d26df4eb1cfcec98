//! Contact between the hand and the object, defined physically for every method: the run ends
//! when a finger's surface comes within `numerics.contact_gap_m` of the object, so runs at
//! different resolutions end at the same instant.

use crate::hand::{Hand, LinkState, LINK_COUNT};
use crate::scene::Scene;
use crate::units::{Real, Vec2};

/// The smallest distance from the hand's outline points `(link, local)` at link states `links`
/// to the object (m); `None` without both.
pub fn gap(
    scene: &Scene,
    outline: &[(usize, Vec2)],
    links: &[LinkState; LINK_COUNT],
) -> Option<Real> {
    let obj = scene.object.as_ref()?;
    scene.hand.as_ref()?;
    let frame = obj.frame();
    Some(Hand::outline_distance(outline, links, |p| {
        obj.distance_in(&frame, p)
    }))
}

/// The gap between the hand, moved by its kinematics to time `t`, and the object as placed at
/// the start (m); `None` without both. What a scene designer asks before running anything.
pub fn gap_at(scene: &Scene, t: Real) -> Option<Real> {
    let hand = scene.hand.as_ref()?;
    let outline = hand.outline(scene.spacing);
    gap(scene, &outline, &hand.links_at(t))
}

/// When the hand's exact kinematics bring it within the contact gap of the object as placed at
/// the start, or its fingers within the contact gap of each other, or `duration_s`: the
/// predicted end of the run (a free object may end it sooner).
pub fn predicted_end_time(scene: &Scene, outline: &[(usize, Vec2)]) -> Real {
    let Some(h) = &scene.hand else {
        return scene.duration;
    };
    let n = 400;
    for k in 0..=n {
        let t = scene.duration * k as Real / n as Real;
        let links = h.links_at(t);
        let touches =
            gap(scene, outline, &links).is_some_and(|g| g <= scene.numerics.contact_gap_m);
        if touches || h.finger_gap(outline, &links) <= scene.numerics.contact_gap_m {
            return t;
        }
    }
    scene.duration
}

/// The first of `points` (a free object's outline, in the world) within one `spacing` of a
/// wall of `tank`, where the run must end: contact with the tank is not modelled.
pub fn point_at_wall(
    tank: &crate::scene::Tank,
    spacing: Real,
    mut points: impl Iterator<Item = Vec2>,
) -> Option<Vec2> {
    let (w, h, dx) = (tank.width, tank.height, spacing);
    points.find(|p| p.x < dx || p.y < dx || p.x > w - dx || p.y > h - dx)
}
