//! URDF text to a validated [`RigidBodyTree`]. Everything `k` or our own
//! kinematics would trip over is rejected here first, with an error naming
//! the file and the element.

use std::collections::{HashMap, HashSet, VecDeque};
use std::path::Path;

use nalgebra::{Unit, Vector3};

use super::{Body, Joint, JointKind, Mimic, RigidBodyTree, ShapeSpec};
use crate::error::UrdfError;
use crate::geometry::{Geometry, MAX_COORDINATE, within_limit};

pub(super) fn build(text: &str, path: &Path) -> Result<RigidBodyTree, UrdfError> {
    let p = || path.to_path_buf();
    // The XML itself is checked before any parser sees it (deep nesting
    // overflows parsers' stacks); then pictures-only problems are marked to
    // be cut out (with a warning each), and the guard checks what is left:
    // all on one scan of the text.
    let scan = super::guard::scan_xml(text, path)?;
    let super::sanitize::Cuts { cut, warnings } = super::sanitize::cuts(&scan.elements, path)?;
    super::guard::validate_scan(&scan.elements, &cut, path)?;
    let robot = super::minify::parse(text, &scan, &cut, path)?;
    if robot.links.is_empty() {
        return Err(UrdfError::NoLinks { path: p() });
    }

    let mut link_index = HashMap::new();
    for (i, link) in robot.links.iter().enumerate() {
        if link_index.insert(link.name.as_str(), i).is_some() {
            return Err(UrdfError::DuplicateLink {
                path: p(),
                name: link.name.clone(),
            });
        }
    }
    let mut joint_names = HashMap::new();
    for (i, joint) in robot.joints.iter().enumerate() {
        if joint_names.insert(joint.name.as_str(), i).is_some() {
            return Err(UrdfError::DuplicateJoint {
                path: p(),
                name: joint.name.clone(),
            });
        }
    }

    // parent_joint[link] = the joint whose child it is.
    let mut parent_joint: Vec<Option<usize>> = vec![None; robot.links.len()];
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); robot.links.len()];
    for (ji, joint) in robot.joints.iter().enumerate() {
        let Some(&parent) = link_index.get(joint.parent.link.as_str()) else {
            return Err(UrdfError::MissingParent {
                path: p(),
                joint: joint.name.clone(),
                link: joint.parent.link.clone(),
            });
        };
        let Some(&child) = link_index.get(joint.child.link.as_str()) else {
            return Err(UrdfError::MissingChild {
                path: p(),
                joint: joint.name.clone(),
                link: joint.child.link.clone(),
            });
        };
        if let Some(first) = parent_joint[child] {
            return Err(UrdfError::TwoParents {
                path: p(),
                link: joint.child.link.clone(),
                first: robot.joints[first].name.clone(),
                second: joint.name.clone(),
            });
        }
        parent_joint[child] = Some(ji);
        children[parent].push(ji);
    }

    let roots: Vec<usize> = (0..robot.links.len())
        .filter(|&i| parent_joint[i].is_none())
        .collect();
    match roots.len() {
        0 => return Err(UrdfError::NoRoot { path: p() }),
        1 => {}
        _ => {
            return Err(UrdfError::MultipleRoots {
                path: p(),
                roots: roots.iter().map(|&i| robot.links[i].name.clone()).collect(),
            });
        }
    }

    // Breadth-first from the root gives parents before children; links it
    // never reaches hang on a cycle (each has a parent, none leads to root).
    let mut order = Vec::with_capacity(robot.links.len());
    let mut queue = VecDeque::from([roots[0]]);
    while let Some(link) = queue.pop_front() {
        order.push(link);
        for &ji in &children[link] {
            queue.push_back(link_index[robot.joints[ji].child.link.as_str()]);
        }
    }
    if order.len() < robot.links.len() {
        let reached: HashSet<usize> = order.iter().copied().collect();
        return Err(UrdfError::Cycle {
            path: p(),
            links: (0..robot.links.len())
                .filter(|i| !reached.contains(i))
                .map(|i| robot.links[i].name.clone())
                .collect(),
        });
    }

    for joint in &robot.joints {
        check_joint(joint, path)?;
    }

    // Variables: independent movable joints, in body order.
    let mut variable_of_joint: HashMap<&str, usize> = HashMap::new();
    let mut variables = Vec::new();
    for (body, &link) in order.iter().enumerate().skip(1) {
        let joint = parent_joint[link].map(|ji| &robot.joints[ji]);
        if let Some(joint) = joint
            && joint.joint_type != urdf_rs::JointType::Fixed
            && joint.mimic.is_none()
        {
            variable_of_joint.insert(joint.name.as_str(), variables.len());
            variables.push(body);
        }
    }

    let mut bodies = Vec::with_capacity(order.len());
    let mut body_of_link = vec![0; robot.links.len()];
    for (body, &link) in order.iter().enumerate() {
        body_of_link[link] = body;
    }
    for &link in &order {
        let urdf_link = &robot.links[link];
        let (parent, joint) = match parent_joint[link] {
            None => (None, None),
            Some(ji) => {
                let joint = &robot.joints[ji];
                let parent = body_of_link[link_index[joint.parent.link.as_str()]];
                (
                    Some(parent),
                    Some(convert_joint(
                        joint,
                        &variable_of_joint,
                        &joint_names,
                        path,
                    )?),
                )
            }
        };
        bodies.push(Body {
            name: urdf_link.name.clone(),
            parent,
            joint,
        });
    }

    // As in urdfdom, a material a visual defines with a colour can be named
    // by other visuals too; robot-level definitions win (inserted last).
    let inline = robot.links.iter().flat_map(|l| &l.visual);
    let materials: HashMap<&str, [f64; 4]> = inline
        .filter_map(|v| v.material.as_ref())
        .chain(&robot.materials)
        .filter(|m| !m.name.is_empty())
        .filter_map(|m| m.color.as_ref().map(|c| (m.name.as_str(), c.rgba.0)))
        .collect();
    let mut collisions = Vec::new();
    let mut visuals = Vec::new();
    for &link in &order {
        let urdf_link = &robot.links[link];
        let body = body_of_link[link];
        for c in &urdf_link.collision {
            collisions.push(ShapeSpec {
                body,
                origin: checked_origin(
                    &c.origin,
                    &format!("link '{}' collision origin", urdf_link.name),
                    path,
                )?,
                geometry: convert_geometry(&c.geometry, &urdf_link.name, path)?,
                rgba: None,
                material: None,
            });
        }
        for v in &urdf_link.visual {
            let rgba = v.material.as_ref().and_then(|m| {
                m.color
                    .as_ref()
                    .map(|c| c.rgba.0)
                    .or_else(|| materials.get(m.name.as_str()).copied())
            });
            visuals.push(ShapeSpec {
                body,
                origin: checked_origin(
                    &v.origin,
                    &format!("link '{}' visual origin", urdf_link.name),
                    path,
                )?,
                geometry: convert_geometry(&v.geometry, &urdf_link.name, path)?,
                rgba,
                material: v
                    .material
                    .as_ref()
                    .map(|m| m.name.clone())
                    .filter(|n| !n.is_empty()),
            });
        }
    }

    Ok(RigidBodyTree {
        source: path.to_path_buf(),
        name: robot.name.clone(),
        bodies,
        variables,
        collisions,
        visuals,
        warnings,
    })
}

fn check_joint(joint: &urdf_rs::Joint, path: &Path) -> Result<(), UrdfError> {
    use urdf_rs::JointType as T;
    let kind = match joint.joint_type {
        T::Floating => Some("floating"),
        T::Planar => Some("planar"),
        T::Spherical => Some("spherical"),
        _ => None,
    };
    if let Some(kind) = kind {
        return Err(UrdfError::UnsupportedJoint {
            path: path.to_path_buf(),
            joint: joint.name.clone(),
            kind: kind.to_string(),
        });
    }
    // Unused limits (fixed and continuous joints) may be inverted, but a
    // NaN or infinity anywhere is a broken file, as for every other number.
    let (lower, upper) = (joint.limit.lower, joint.limit.upper);
    if !lower.is_finite() || !upper.is_finite() {
        return Err(UrdfError::NonFinite {
            path: path.to_path_buf(),
            element: format!("joint '{}'", joint.name),
            what: "limit".into(),
        });
    }
    if matches!(joint.joint_type, T::Revolute | T::Prismatic) && lower > upper {
        return Err(UrdfError::BadLimits {
            path: path.to_path_buf(),
            joint: joint.name.clone(),
            lower,
            upper,
        });
    }
    Ok(())
}

fn convert_joint(
    joint: &urdf_rs::Joint,
    variable_of_joint: &HashMap<&str, usize>,
    joint_names: &HashMap<&str, usize>,
    path: &Path,
) -> Result<Joint, UrdfError> {
    use urdf_rs::JointType as T;
    let element = format!("joint '{}'", joint.name);
    let origin = checked_origin(&joint.origin, &format!("{element} origin"), path)?;
    let axis = || -> Result<Unit<Vector3<f64>>, UrdfError> {
        let a = Vector3::from(joint.axis.xyz.0);
        if !a.iter().all(|v| v.is_finite()) {
            return Err(UrdfError::NonFinite {
                path: path.to_path_buf(),
                element: element.clone(),
                what: "axis".into(),
            });
        }
        // Beyond the limit the norm overflows and the "unit" axis comes out
        // zero, which would turn joint rotations into scalings.
        if let Some(&value) = a.iter().find(|v| !within_limit(**v)) {
            return Err(UrdfError::BeyondLimit {
                path: path.to_path_buf(),
                element: element.clone(),
                what: "axis component".into(),
                value,
            });
        }
        Unit::try_new(a, 1e-12).ok_or_else(|| UrdfError::ZeroAxis {
            path: path.to_path_buf(),
            joint: joint.name.clone(),
        })
    };
    // As `k` reads URDF limits: equal lower and upper mean unlimited. (Not
    // through `k::Joint::from`, which panics on the NaN or inverted limits
    // a fixed or continuous joint may carry, unused as they are.)
    let (lower, upper) = (joint.limit.lower, joint.limit.upper);
    let limits = (upper - lower != 0.0).then_some((lower, upper));
    let kind = match joint.joint_type {
        T::Fixed => JointKind::Fixed,
        T::Revolute => JointKind::Revolute { axis: axis()? },
        T::Continuous => JointKind::Continuous { axis: axis()? },
        T::Prismatic => JointKind::Prismatic { axis: axis()? },
        _ => unreachable!("unsupported joint types are rejected by check_joint"),
    };
    let limits = match kind {
        JointKind::Revolute { .. } | JointKind::Prismatic { .. } => limits,
        _ => None,
    };
    let mimic = match &joint.mimic {
        None => None,
        Some(m) => {
            if !joint_names.contains_key(m.joint.as_str()) {
                return Err(UrdfError::MimicMissing {
                    path: path.to_path_buf(),
                    joint: joint.name.clone(),
                    target: m.joint.clone(),
                });
            }
            let Some(&variable) = variable_of_joint.get(m.joint.as_str()) else {
                return Err(UrdfError::MimicChain {
                    path: path.to_path_buf(),
                    joint: joint.name.clone(),
                    target: m.joint.clone(),
                });
            };
            let multiplier = m.multiplier.unwrap_or(1.0);
            let offset = m.offset.unwrap_or(0.0);
            if !multiplier.is_finite() || !offset.is_finite() {
                return Err(UrdfError::NonFinite {
                    path: path.to_path_buf(),
                    element,
                    what: "mimic".into(),
                });
            }
            Some(Mimic {
                variable,
                multiplier,
                offset,
            })
        }
    };
    let mimic = if kind == JointKind::Fixed {
        None
    } else {
        mimic
    };
    Ok(Joint {
        name: joint.name.clone(),
        kind,
        origin,
        limits,
        variable: variable_of_joint.get(joint.name.as_str()).copied(),
        mimic,
    })
}

fn checked_origin(
    pose: &urdf_rs::Pose,
    element: &str,
    path: &Path,
) -> Result<nalgebra::Isometry3<f64>, UrdfError> {
    if !pose
        .xyz
        .0
        .iter()
        .chain(pose.rpy.0.iter())
        .all(|v| v.is_finite())
    {
        return Err(UrdfError::NonFinite {
            path: path.to_path_buf(),
            element: element.to_string(),
            what: "origin".into(),
        });
    }
    if let Some(&value) = pose.xyz.0.iter().find(|v| !within_limit(**v)) {
        return Err(UrdfError::BeyondLimit {
            path: path.to_path_buf(),
            element: element.to_string(),
            what: "origin coordinate".into(),
            value,
        });
    }
    Ok(k::urdf::isometry_from(pose))
}

fn convert_geometry(g: &urdf_rs::Geometry, link: &str, path: &Path) -> Result<Geometry, UrdfError> {
    let positive = |what: &str, value: f64| {
        if value.is_finite() && value > 0.0 {
            if value > MAX_COORDINATE {
                return Err(UrdfError::BeyondLimit {
                    path: path.to_path_buf(),
                    element: format!("link '{link}'"),
                    what: what.to_string(),
                    value,
                });
            }
            Ok(value)
        } else {
            Err(UrdfError::BadDimension {
                path: path.to_path_buf(),
                link: link.to_string(),
                what: what.to_string(),
                value,
            })
        }
    };
    Ok(match g {
        urdf_rs::Geometry::Box { size } => Geometry::Box {
            size: Vector3::new(
                positive("box size x", size.0[0])?,
                positive("box size y", size.0[1])?,
                positive("box size z", size.0[2])?,
            ),
        },
        urdf_rs::Geometry::Cylinder { radius, length } => Geometry::Cylinder {
            radius: positive("cylinder radius", *radius)?,
            length: positive("cylinder length", *length)?,
        },
        urdf_rs::Geometry::Sphere { radius } => Geometry::Sphere {
            radius: positive("sphere radius", *radius)?,
        },
        urdf_rs::Geometry::Mesh { filename, scale } => Geometry::Mesh {
            filename: filename.clone(),
            scale: mesh_scale(scale.as_ref().map(|s| s.0), link, path)?,
        },
        urdf_rs::Geometry::Capsule { radius, length } => Geometry::Capsule {
            radius: positive("capsule radius", *radius)?,
            // Length 0 is a sphere: still a capsule.
            length: if *length == 0.0 {
                0.0
            } else {
                positive("capsule length", *length)?
            },
        },
    })
}

/// A mesh scale factor may be negative (a mirrored part, as xacro macros
/// write left and right from one mesh); zero would flatten it.
fn mesh_scale(scale: Option<[f64; 3]>, link: &str, path: &Path) -> Result<Vector3<f64>, UrdfError> {
    let s = scale.unwrap_or([1.0; 3]);
    for (axis, value) in ["x", "y", "z"].iter().zip(s) {
        if !value.is_finite() || value == 0.0 {
            return Err(UrdfError::BadScale {
                path: path.to_path_buf(),
                link: link.to_string(),
                what: format!("mesh scale {axis}"),
                value,
            });
        }
    }
    Ok(Vector3::from(s))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_parser_panic_is_an_input_error() {
        // Past the guard (which rejects it first), this panics RustyXML.
        let text = r#"<robot name="r" xmlns:xmlns="a"><link name="a"/></robot>"#;
        let e =
            super::super::minify::parse_text(text, Path::new("t.urdf")).expect_err("cannot parse");
        assert!(e.to_string().starts_with("t.urdf: malformed URDF"), "{e}");
    }
}
