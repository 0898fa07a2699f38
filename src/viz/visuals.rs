//! A [`Scene`] from loaded models: each link drawn by its URDF `<visual>`s in
//! their material colours, or by its `<collision>`s where it has no visual.
//!
//! Mesh files are not read here: the caller supplies their triangles through
//! a [`MeshSource`], so the pictures use whatever mesh loading the rest of the
//! program uses, and a mesh it cannot supply is reported, not fatal.

use std::sync::Arc;

use nalgebra::{Isometry3, Point3};

use super::VizError;
use super::scene::{DEFAULT_ROBOT_RGBA, DEFAULT_WORLD_RGBA, Material, Scene, SceneShape, Solid};
use crate::geometry::Geometry;
use crate::mesh::TriangleMesh;
use crate::robot::{RigidBodyTree, ShapeSpec};

/// Supplies the triangles of a mesh `<visual>` or `<collision>` of a tree
/// (the tree tells where relative file names start); `None` when they are
/// not available.
pub type MeshSource<'a> = dyn FnMut(&RigidBodyTree, &ShapeSpec) -> Option<Arc<TriangleMesh>> + 'a;

/// A [`MeshSource`] that has no meshes: mesh visuals fall back to the link's
/// collision primitives.
pub fn no_meshes(_: &RigidBodyTree, _: &ShapeSpec) -> Option<Arc<TriangleMesh>> {
    None
}

/// One model placed for the pictures.
#[derive(Clone, Copy)]
pub struct Posed<'a> {
    /// The model.
    pub tree: &'a RigidBodyTree,
    /// Joint configuration, as [`RigidBodyTree::body_poses`] takes it.
    pub q: &'a [f64],
}

/// The scene of a robot (shapes in its root-link frame) among a world (shapes
/// in the world frame). `robot_centre` is the planner's pivot in the root
/// frame. Returns the scene and one line per shape that could not be drawn
/// as the URDF asks.
pub fn scene_from_models(
    robot: Posed<'_>,
    world: Posed<'_>,
    robot_centre: Point3<f64>,
    meshes: &mut MeshSource<'_>,
) -> Result<(Scene, Vec<String>), VizError> {
    let mut warnings = Vec::new();
    let robot_shapes = shapes(robot, DEFAULT_ROBOT_RGBA, meshes, &mut warnings)?;
    let world_shapes = shapes(world, DEFAULT_WORLD_RGBA, meshes, &mut warnings)?;
    let scene = Scene {
        world: world_shapes,
        robot: robot_shapes,
        robot_root: robot.tree.root().name.clone(),
        robot_centre,
    };
    Ok((scene, warnings))
}

/// The drawable shapes of one model, link by link in the tree's order.
pub fn shapes(
    model: Posed<'_>,
    default_rgba: [f64; 4],
    meshes: &mut MeshSource<'_>,
    warnings: &mut Vec<String>,
) -> Result<Vec<SceneShape>, VizError> {
    let tree = model.tree;
    let mut poses = Vec::new();
    tree.body_poses(&Isometry3::identity(), model.q, &mut poses)
        .map_err(|source| VizError::Model {
            model: tree.name().to_string(),
            source: Box::new(source),
        })?;
    let mut out = Vec::new();
    for (b, body) in tree.bodies().iter().enumerate() {
        let place = |spec: &ShapeSpec, solid: Solid, material: Material| SceneShape {
            link: body.name.clone(),
            solid,
            pose: poses[b] * spec.origin,
            material,
        };
        let collisions: Vec<&ShapeSpec> =
            tree.collisions().iter().filter(|s| s.body == b).collect();
        let visuals: Vec<&ShapeSpec> = tree.visuals().iter().filter(|s| s.body == b).collect();
        let default = Material::rgba(default_rgba);
        if visuals.is_empty() {
            for spec in collisions {
                match solid(tree, spec, meshes) {
                    Ok(s) => out.push(place(spec, s, default.clone())),
                    Err(file) => warnings.push(format!(
                        "link '{}': mesh {file:?} is not loaded; not drawn",
                        body.name
                    )),
                }
            }
            continue;
        }
        // The first visual whose mesh is missing, and the colour it asked for.
        let mut missing: Option<(String, Material)> = None;
        for spec in visuals {
            let material = Material {
                name: spec.material.clone(),
                rgba: spec.rgba.unwrap_or(default_rgba),
            };
            match solid(tree, spec, meshes) {
                Ok(s) => out.push(place(spec, s, material)),
                Err(file) => {
                    missing.get_or_insert((file, material));
                }
            }
        }
        let Some((file, material)) = missing else {
            continue;
        };
        let before = out.len();
        for spec in collisions {
            if let Ok(s) = solid(tree, spec, meshes) {
                out.push(place(spec, s, material.clone()));
            }
        }
        warnings.push(if out.len() > before {
            format!(
                "link '{}': visual mesh {file:?} is not loaded; drawing its collision geometry instead",
                body.name
            )
        } else {
            format!(
                "link '{}': visual mesh {file:?} is not loaded and there is no collision geometry to draw instead; not drawn",
                body.name
            )
        });
    }
    Ok(out)
}

/// The solid of a shape, or the file name of a mesh the source lacks.
fn solid(
    tree: &RigidBodyTree,
    spec: &ShapeSpec,
    meshes: &mut MeshSource<'_>,
) -> Result<Solid, String> {
    match &spec.geometry {
        Geometry::Mesh { filename, .. } => meshes(tree, spec)
            .map(Solid::Mesh)
            .ok_or_else(|| filename.clone()),
        g => Ok(Solid::Primitive(g.clone())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const URDF: &str = r#"<?xml version="1.0"?>
<robot name="painted">
  <material name="brass"><color rgba="0.8 0.6 0.2 1"/></material>
  <link name="base">
    <visual>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
      <material name="brass"/>
    </visual>
    <collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision>
  </link>
  <link name="inline">
    <visual>
      <geometry><sphere radius="0.05"/></geometry>
      <material name=""><color rgba="0 0 1 0.5"/></material>
    </visual>
  </link>
  <link name="bare">
    <collision><geometry><cylinder radius="0.01" length="0.1"/></geometry></collision>
  </link>
  <link name="meshed">
    <visual><geometry><mesh filename="cover.stl"/></geometry><material name="brass"/></visual>
    <collision><geometry><sphere radius="0.02"/></geometry></collision>
  </link>
  <joint name="a" type="fixed"><parent link="base"/><child link="inline"/>
    <origin xyz="0 0 0.3"/></joint>
  <joint name="b" type="fixed"><parent link="base"/><child link="bare"/></joint>
  <joint name="c" type="fixed"><parent link="base"/><child link="meshed"/></joint>
</robot>"#;

    fn tree() -> RigidBodyTree {
        RigidBodyTree::from_urdf_str(URDF, "painted.urdf").expect("urdf")
    }

    fn triangle() -> Arc<TriangleMesh> {
        Arc::new(TriangleMesh {
            vertices: vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(0.1, 0.0, 0.0),
                Point3::new(0.0, 0.1, 0.0),
            ],
            triangles: vec![[0, 1, 2]],
        })
    }

    #[test]
    fn visuals_in_their_colours_collisions_where_there_is_none() {
        let t = tree();
        let mut warnings = Vec::new();
        let model = Posed { tree: &t, q: &[] };
        let mut source = |_: &RigidBodyTree, _: &ShapeSpec| Some(triangle());
        let s = shapes(model, DEFAULT_WORLD_RGBA, &mut source, &mut warnings).expect("shapes");
        assert!(warnings.is_empty(), "{warnings:?}");
        let links: Vec<&str> = s.iter().map(|s| s.link.as_str()).collect();
        assert_eq!(links, ["base", "inline", "bare", "meshed"]);
        // The visual box (10 cm), not the collision box (20 cm).
        assert!(matches!(&s[0].solid, Solid::Primitive(Geometry::Box { size }) if size.x == 0.1));
        assert_eq!(s[0].material.name.as_deref(), Some("brass"));
        assert_eq!(s[0].material.rgb8(), (204, 153, 51));
        // An inline colour: unnamed, with its own opacity.
        assert_eq!(s[1].material, Material::rgba([0.0, 0.0, 1.0, 0.5]));
        assert!((s[1].pose.translation.z - 0.3).abs() < 1e-12);
        // No visual: the collision cylinder in the default colour.
        assert!(matches!(
            &s[2].solid,
            Solid::Primitive(Geometry::Cylinder { .. })
        ));
        assert_eq!(s[2].material, Material::rgba(DEFAULT_WORLD_RGBA));
        // The mesh visual as the source supplied it, in its material.
        assert!(matches!(&s[3].solid, Solid::Mesh(m) if m.triangles.len() == 1));
        assert_eq!(s[3].material.name.as_deref(), Some("brass"));
    }

    #[test]
    fn a_missing_mesh_falls_back_to_the_collision_shapes_with_a_warning() {
        let t = tree();
        let robot = Posed { tree: &t, q: &[] };
        let (scene, warnings) =
            scene_from_models(robot, robot, Point3::origin(), &mut no_meshes).expect("scene");
        let meshed: Vec<&SceneShape> = scene.robot.iter().filter(|s| s.link == "meshed").collect();
        assert_eq!(meshed.len(), 1);
        assert!(matches!(
            &meshed[0].solid,
            Solid::Primitive(Geometry::Sphere { .. })
        ));
        assert_eq!(meshed[0].material.name.as_deref(), Some("brass"));
        // Once for the robot, once for the world.
        assert_eq!(warnings.len(), 2, "{warnings:?}");
        assert!(warnings[0].contains("meshed") && warnings[0].contains("cover.stl"));
        assert_eq!(scene.robot_root, "base");
        let bare = scene.world.iter().find(|s| s.link == "bare").expect("bare");
        assert_eq!(bare.material, Material::rgba(DEFAULT_WORLD_RGBA));
    }

    #[test]
    fn a_material_defined_in_one_visual_colours_the_others_that_name_it() {
        let urdf = r#"<robot name="r">
  <link name="a"><visual><geometry><sphere radius="0.1"/></geometry>
    <material name="red"><color rgba="1 0 0 1"/></material></visual></link>
  <link name="b"><visual><geometry><sphere radius="0.1"/></geometry>
    <material name="red"/></visual></link>
  <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint>
</robot>"#;
        let t = RigidBodyTree::from_urdf_str(urdf, "r.urdf").expect("urdf");
        let model = Posed { tree: &t, q: &[] };
        let s = shapes(model, DEFAULT_ROBOT_RGBA, &mut no_meshes, &mut Vec::new()).expect("shapes");
        assert_eq!(s[1].material.rgb8(), (255, 0, 0));
        assert_eq!(s[1].material.name.as_deref(), Some("red"));
    }

    #[test]
    fn a_wrong_configuration_is_an_error() {
        let t = tree();
        let bad = Posed {
            tree: &t,
            q: &[0.5],
        };
        let err = scene_from_models(bad, bad, Point3::origin(), &mut no_meshes).expect_err("q");
        assert!(matches!(err, VizError::Model { .. }), "{err}");
    }
}
