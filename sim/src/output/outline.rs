//! The scene as polygons to draw, in world coordinates, from the geometry the simulator uses:
//! the tank, the object's outline and every solid bar of the hand (with its thickness) at a
//! given time of its kinematics. The service's web page draws scenes and answers with it.

use crate::geometry::Shape;
use crate::scene::Scene;
use crate::units::{Real, Vec2};
use serde::{Deserialize, Serialize};

/// Polygons of a scene at one instant (m, world frame).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct SceneOutline {
    pub tank: [Real; 2],
    /// The water's surface height, when there is a free surface.
    pub water_top: Option<Real>,
    /// The object's outline, counter-clockwise (a circle sampled at 64 points).
    pub object: Option<Vec<[Real; 2]>>,
    /// The object's centre of gravity.
    pub object_cog: Option<[Real; 2]>,
    /// The hand's bars (palm, then left and right proximal and distal links), four corners each.
    pub hand: Vec<Vec<[Real; 2]>>,
    /// The fingertips (left, right).
    pub tips: Option<[[Real; 2]; 2]>,
    pub time_s: Real,
}

/// The outline of `scene` with the hand at time `t` of its prescribed motion.
pub fn scene_outline(scene: &Scene, t: Real) -> SceneOutline {
    let object = scene.object.as_ref().map(|o| {
        let local: Vec<Vec2> = match &o.shape {
            Shape::Polygon { vertices, .. } => vertices.clone(),
            Shape::Circle { radius, .. } => (0..64)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as Real / 64.0;
                    Vec2::new(a.cos(), a.sin()) * *radius
                })
                .collect(),
        };
        local.iter().map(|p| o.to_world(*p).to_array()).collect()
    });
    let (hand, tips) = match &scene.hand {
        None => (Vec::new(), None),
        Some(h) => {
            let links = h.links_at(t);
            let bars = h
                .bars()
                .iter()
                .map(|(link, c, half)| {
                    let l = &links[*link];
                    [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
                        .iter()
                        .map(|(sx, sy)| {
                            l.position(*c + Vec2::new(sx * half.x, sy * half.y))
                                .to_array()
                        })
                        .collect()
                })
                .collect();
            let [a, b] = h.tips_at(t);
            (bars, Some([a.to_array(), b.to_array()]))
        }
    };
    SceneOutline {
        tank: [scene.tank.width, scene.tank.height],
        water_top: scene.water.has_free_surface().then(|| scene.water.top()),
        object,
        object_cog: scene
            .object
            .as_ref()
            .map(|o| o.center_of_gravity().to_array()),
        hand,
        tips,
        time_s: t,
    }
}
