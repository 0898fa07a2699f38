//! The scene tessellated once for all pictures of a call, each face with the
//! colour of its material, and the legend lines those materials make.

use nalgebra::Isometry3;

use super::VizError;
use super::bounds::Aabb;
use super::legend::LegendEntry;
use super::overlay::Glyph;
use super::raster::{PaintFace, Rgb};
use super::scene::{Material, Scene, SceneShape};
use super::tessellate::{Detail, Face, tessellate};

/// World solids are drawn at this share of their material's opacity, so the
/// robot among them stays visible.
pub(crate) const WORLD_OPACITY: f64 = 0.5;
/// Opacity of the robot (times its material's).
pub(crate) const ROBOT_ALPHA: f64 = 0.92;
/// Opacity of the robot's ghosts along the path (times its material's).
pub(crate) const GHOST_ALPHA: f64 = 0.2;

/// A material as pictures use it.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Tint {
    pub colour: Rgb,
    /// The material's own opacity.
    pub alpha: f64,
    /// Legend text: the material's name, or "robot" / "world".
    pub label: String,
}

impl Tint {
    fn of(m: &Material, unnamed: &str) -> Tint {
        Tint {
            colour: m.rgb8(),
            alpha: m.alpha(),
            label: m.name.clone().unwrap_or_else(|| unnamed.to_string()),
        }
    }
}

/// The tessellated scene.
pub(crate) struct Solids {
    world: Vec<(Tint, Vec<Face>)>,
    /// Robot faces in the root-link frame, with the index of their shape.
    robot: Vec<(u32, Face)>,
    robot_tints: Vec<Tint>,
}

/// The first tint of each label, in order of first appearance.
fn distinct<'a>(tints: impl Iterator<Item = &'a Tint>) -> Vec<&'a Tint> {
    let mut out: Vec<&Tint> = Vec::new();
    for t in tints {
        if !out.iter().any(|o| o.label == t.label) {
            out.push(t);
        }
    }
    out
}

impl Solids {
    pub fn new(scene: &Scene, detail: Detail) -> Result<Solids, VizError> {
        let tessellated = |shapes: &[SceneShape], unnamed: &str| {
            shapes
                .iter()
                .map(|s| Ok((Tint::of(&s.material, unnamed), tessellate(s, detail)?)))
                .collect::<Result<Vec<_>, VizError>>()
        };
        let world = tessellated(&scene.world, "world")?;
        let mut robot = Vec::new();
        let mut robot_tints = Vec::new();
        for ((tint, faces), i) in tessellated(&scene.robot, "robot")?.into_iter().zip(0u32..) {
            robot.extend(faces.into_iter().map(|f| (i, f)));
            robot_tints.push(tint);
        }
        Ok(Solids {
            world,
            robot,
            robot_tints,
        })
    }

    pub fn has_robot(&self) -> bool {
        !self.robot.is_empty()
    }

    pub fn world_faces(&self) -> Vec<PaintFace> {
        self.world
            .iter()
            .flat_map(|(tint, faces)| {
                let alpha = WORLD_OPACITY * tint.alpha;
                faces
                    .iter()
                    .map(move |f| PaintFace::from_face(f, tint.colour, alpha, None))
            })
            .collect()
    }

    /// The robot at `pose`: solid, or as a ghost (each shape one outline)
    /// when `ghost` numbers the pose.
    pub fn robot_faces(
        &self,
        pose: &Isometry3<f64>,
        alpha: f64,
        ghost: Option<u32>,
    ) -> Vec<PaintFace> {
        let shapes = self.robot_tints.len() as u32;
        self.robot
            .iter()
            .map(|(i, f)| {
                let group = ghost.map(|g| g.saturating_mul(shapes).saturating_add(*i));
                let tint = &self.robot_tints[*i as usize];
                PaintFace::from_face(&f.transformed(pose), tint.colour, alpha * tint.alpha, group)
            })
            .collect()
    }

    pub fn world_bounds(&self) -> Aabb {
        let mut b = Aabb::empty();
        for (_, faces) in &self.world {
            b.add_faces(faces);
        }
        b
    }

    pub fn robot_bounds(&self, pose: &Isometry3<f64>) -> Aabb {
        let mut b = Aabb::empty();
        for (_, f) in &self.robot {
            for p in &f.verts {
                b.add(&(pose * p));
            }
        }
        b
    }

    /// What to call the robot: its one material's name, else "robot".
    pub fn robot_name(&self) -> &str {
        match distinct(self.robot_tints.iter()).as_slice() {
            [only] => &only.label,
            _ => "robot",
        }
    }

    /// Legend lines for the world's materials, then the robot's (each
    /// robot label followed by `robot_suffix`, e.g. " at start").
    pub fn legend(&self, robot_suffix: &str) -> Vec<LegendEntry> {
        let world = distinct(self.world.iter().map(|(t, _)| t)).into_iter();
        let mut out: Vec<LegendEntry> = world
            .map(|t| LegendEntry {
                label: t.label.clone(),
                colour: t.colour,
                alpha: t.alpha,
                glyph: Glyph::Fill,
            })
            .collect();
        if self.has_robot() {
            out.extend(
                distinct(self.robot_tints.iter())
                    .into_iter()
                    .map(|t| LegendEntry {
                        label: format!("{}{robot_suffix}", t.label),
                        colour: t.colour,
                        alpha: ROBOT_ALPHA * t.alpha,
                        glyph: Glyph::Fill,
                    }),
            );
        }
        out
    }

    /// The legend line of the robot's ghosts.
    pub fn ghost_legend(&self) -> Option<LegendEntry> {
        let first = self.robot_tints.first()?;
        Some(LegendEntry {
            label: format!("{} along the path", self.robot_name()),
            colour: first.colour,
            alpha: GHOST_ALPHA * first.alpha,
            glyph: Glyph::Fill,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::viz::scene::DEFAULT_ROBOT_RGBA;
    use crate::viz::tessellate::FIGURE_DETAIL;
    use crate::viz::test_scene;

    #[test]
    fn legend_names_materials_and_falls_back_to_robot_and_world() {
        let mut scene = test_scene::scene();
        let solids = Solids::new(&scene, FIGURE_DETAIL).expect("solids");
        let labels: Vec<String> = solids
            .legend(" at start")
            .into_iter()
            .map(|e| e.label)
            .collect();
        assert_eq!(labels, ["case", "countershaft", "robot at start"]);
        assert_eq!(solids.legend("")[0].colour, (128, 128, 128));
        assert_eq!(solids.legend("")[1].colour, (214, 150, 40));

        // Unnamed world colours say "world"; a robot with one named material
        // is called by that name.
        for s in &mut scene.world {
            s.material.name = None;
        }
        for s in &mut scene.robot {
            s.material = Material {
                name: Some("shaft".to_string()),
                rgba: DEFAULT_ROBOT_RGBA,
            };
        }
        let solids = Solids::new(&scene, FIGURE_DETAIL).expect("solids");
        let labels: Vec<String> = solids.legend("").into_iter().map(|e| e.label).collect();
        assert_eq!(labels, ["world", "shaft"]);
        assert_eq!(solids.robot_name(), "shaft");
        let ghost = solids.ghost_legend().expect("ghost");
        assert_eq!(ghost.label, "shaft along the path");
    }
}
