//! A small synthetic gearbox for the picture tests: an open-topped case of
//! five plates, a countershaft gear inside it (both in named materials), and
//! a two-cylinder part in the default robot colour lifted out of the case
//! while it turns.

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

use super::scene::{
    DEFAULT_ROBOT_RGBA, Material, PathView, Scene, SceneShape, SearchView, Solid, TreeView,
};
use crate::geometry::Geometry;

pub fn case_material() -> Material {
    Material {
        name: Some("case".to_string()),
        rgba: [128.0 / 255.0, 128.0 / 255.0, 128.0 / 255.0, 0.5],
    }
}

pub fn gear_material() -> Material {
    Material {
        name: Some("countershaft".to_string()),
        rgba: [214.0 / 255.0, 150.0 / 255.0, 40.0 / 255.0, 1.0],
    }
}

fn plate(link: &str, size: [f64; 3], at: [f64; 3]) -> SceneShape {
    SceneShape {
        link: link.to_string(),
        solid: Solid::Primitive(Geometry::Box {
            size: Vector3::new(size[0], size[1], size[2]),
        }),
        pose: Isometry3::translation(at[0], at[1], at[2]),
        material: case_material(),
    }
}

pub fn scene() -> Scene {
    let t = 0.01;
    let world = vec![
        plate("case_bottom", [0.30, 0.20, t], [0.0, 0.0, t / 2.0]),
        plate("case_wall_xmin", [t, 0.20, 0.15], [-0.15, 0.0, 0.075]),
        plate("case_wall_xmax", [t, 0.20, 0.15], [0.15, 0.0, 0.075]),
        plate("case_wall_ymin", [0.30, t, 0.15], [0.0, -0.10, 0.075]),
        plate("case_wall_ymax", [0.30, t, 0.15], [0.0, 0.10, 0.075]),
        SceneShape {
            link: "countershaft_gear_2".to_string(),
            solid: Solid::Primitive(Geometry::Cylinder {
                radius: 0.04,
                length: 0.03,
            }),
            material: gear_material(),
            // Axis along world x.
            pose: Isometry3::from_parts(
                Translation3::new(0.03, 0.045, 0.06),
                UnitQuaternion::from_axis_angle(&Vector3::y_axis(), std::f64::consts::FRAC_PI_2),
            ),
        },
    ];
    // Part: a shaft along root x with a gear on it; root frame at the
    // shaft's middle.
    let x_axis = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), std::f64::consts::FRAC_PI_2);
    let robot = vec![
        SceneShape {
            link: "input_shaft".to_string(),
            solid: Solid::Primitive(Geometry::Cylinder {
                radius: 0.012,
                length: 0.24,
            }),
            material: Material::rgba(DEFAULT_ROBOT_RGBA),
            pose: Isometry3::from_parts(Translation3::identity(), x_axis),
        },
        SceneShape {
            link: "input_gear".to_string(),
            solid: Solid::Primitive(Geometry::Cylinder {
                radius: 0.035,
                length: 0.025,
            }),
            material: Material::rgba(DEFAULT_ROBOT_RGBA),
            pose: Isometry3::from_parts(Translation3::new(-0.03, 0.0, 0.0), x_axis),
        },
    ];
    Scene {
        world,
        robot,
        robot_root: "part_root".to_string(),
        robot_centre: Point3::new(-0.01, 0.0, 0.0),
    }
}

/// 20 poses: the part starts in the case at z = 6 cm and rises to
/// z = 30 cm, turning 60 degrees about z and 30 degrees about x.
pub fn path() -> PathView {
    let n = 20;
    let poses = (0..n)
        .map(|i| {
            let s = i as f64 / (n - 1) as f64;
            let rot = UnitQuaternion::from_euler_angles(
                s * std::f64::consts::FRAC_PI_6,
                0.0,
                s * std::f64::consts::FRAC_PI_3,
            );
            Isometry3::from_parts(
                Translation3::new(-0.02 + 0.05 * s, -0.045 + 0.03 * s, 0.06 + 0.24 * s),
                rot,
            )
        })
        .collect();
    PathView { poses }
}

fn tree(from: Point3<f64>, step: Vector3<f64>, n: usize) -> TreeView {
    let mut centres = Vec::new();
    let mut parents = Vec::new();
    for i in 0..n {
        let wiggle = Vector3::new(
            0.02 * ((i as f64) * 1.7).sin(),
            0.02 * ((i as f64) * 2.3).cos(),
            0.0,
        );
        centres.push(from + step * i as f64 + wiggle);
        parents.push(if i == 0 { None } else { Some((i - 1) / 2) });
    }
    TreeView { centres, parents }
}

pub fn search() -> SearchView {
    let trees = vec![
        tree(
            Point3::new(-0.03, -0.045, 0.06),
            Vector3::new(0.004, 0.002, 0.009),
            15,
        ),
        tree(
            Point3::new(0.02, -0.015, 0.30),
            Vector3::new(-0.003, 0.001, -0.008),
            12,
        ),
    ];
    let samples = (0..30)
        .map(|i| {
            let f = i as f64;
            Point3::new(
                0.14 * (f * 0.77).sin(),
                0.09 * (f * 1.31).cos(),
                0.02 + 0.3 * (0.5 + 0.5 * (f * 0.53).sin()),
            )
        })
        .collect();
    SearchView { trees, samples }
}
