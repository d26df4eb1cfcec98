//! Contact between the hand and the object, defined physically for every method: the run ends
//! when a finger's surface comes within `numerics.contact_gap_m` of the object, so runs at
//! different resolutions end at the same instant.

use crate::hand::{Hand, LinkState, LINK_COUNT};
use crate::result::EndReason;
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

/// What a run's state says about its end, the same rule for every method: a free object at a
/// wall, then a finger within `contact_gap_m` of the object, then the fingers within it of each
/// other, then `duration_s` reached; `None` while the run goes on. `gap` and `finger_gap` are
/// the latest measured ones (m).
pub fn end_reason(
    scene: &Scene,
    time: Real,
    object_at_wall: bool,
    gap: Option<Real>,
    finger_gap: Option<Real>,
) -> Option<EndReason> {
    let within = |g: Option<Real>| g.is_some_and(|g| g <= scene.numerics.contact_gap_m);
    if object_at_wall {
        Some(EndReason::ObjectAtWall)
    } else if within(gap) {
        Some(EndReason::Contact)
    } else if within(finger_gap) {
        Some(EndReason::FingersMet)
    } else if time >= scene.duration * (1.0 - 1e-12) {
        Some(EndReason::MaxTime)
    } else {
        None
    }
}

/// The gap between the hand, moved by its kinematics to time `t`, and the object as placed at
/// the start (m); `None` without both. What a scene designer asks before running anything.
pub fn gap_at(scene: &Scene, t: Real) -> Option<Real> {
    let hand = scene.hand.as_ref()?;
    let outline = hand.outline(scene.spacing);
    gap(scene, &outline, &hand.links_at(t))
}

/// Instants at which [`predicted_end_time`] checks a run of `duration_s`.
const END_CHECKS: usize = 400;

/// When the hand's exact kinematics bring it within the contact gap of the object as placed at
/// the start, or its fingers within the contact gap of each other, or `duration_s`: the
/// predicted end of the run (a free object may end it sooner).
pub fn predicted_end_time(scene: &Scene, outline: &[(usize, Vec2)]) -> Real {
    first_touch(scene, outline, scene.duration).unwrap_or(scene.duration)
}

/// The first instant up to `horizon` at which the run would end as [`predicted_end_time`] says
/// (hand within the contact gap of the object, or fingers of each other), checked at that
/// function's instants; `None` when the kinematics stay clear until `horizon`.
pub fn first_touch(scene: &Scene, outline: &[(usize, Vec2)], horizon: Real) -> Option<Real> {
    let h = scene.hand.as_ref()?;
    (0..=END_CHECKS)
        .map(|k| scene.duration * k as Real / END_CHECKS as Real)
        .take_while(|t| *t <= horizon)
        .find(|t| {
            let links = h.links_at(*t);
            let touches =
                gap(scene, outline, &links).is_some_and(|g| g <= scene.numerics.contact_gap_m);
            touches || h.finger_gap(outline, &links) <= scene.numerics.contact_gap_m
        })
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{parse, EXAMPLE_SCENE_JSON};

    /// The example's fingers close onto the object before its duration ends: the first touch
    /// is the predicted end, found by any horizon past it and by none before it, and the gap
    /// there is within the contact gap while an instant earlier it is not.
    #[test]
    fn the_first_touch_is_the_predicted_end_within_its_horizon() {
        let scene = parse(EXAMPLE_SCENE_JSON).expect("example");
        let hand = scene.hand.as_ref().expect("a hand");
        let outline = hand.outline(scene.spacing);
        let end = predicted_end_time(&scene, &outline);
        assert!(
            end > 0.0 && end < scene.duration,
            "the example touches at {end}"
        );
        assert_eq!(first_touch(&scene, &outline, scene.duration), Some(end));
        assert_eq!(first_touch(&scene, &outline, end), Some(end));
        let before = end - scene.duration / END_CHECKS as Real;
        assert_eq!(
            first_touch(&scene, &outline, 0.999 * before + 0.001 * end),
            None
        );
        let gap_of = |t: Real| gap(&scene, &outline, &hand.links_at(t)).expect("a gap");
        assert!(gap_of(end) <= scene.numerics.contact_gap_m);
        assert!(gap_of(before) > scene.numerics.contact_gap_m);
    }
}
