//! Binary glTF 2.0 export: the world and the part as triangle meshes, one
//! node per link, and the path as an animation of the part's root node.
//!
//! The JSON document is built with `gltf-json`; only the GLB container
//! framing (12-byte header, JSON chunk, BIN chunk) is written by hand.

use std::collections::BTreeMap;
use std::path::Path;

use gltf_json as json;
use json::accessor::{ComponentType, GenericComponentType, Type};
use json::animation::{Interpolation, Property};
use json::buffer::Target;
use json::material::{AlphaMode, PbrBaseColorFactor, PbrMetallicRoughness, StrengthFactor};
use json::mesh::{Mode, Semantic};
use json::validation::{Checked, USize64};
use json::{Index, Root};
use nalgebra::Vector4;

use super::VizError;
use super::mesh::{self, Face, GLTF_DETAIL, Role};
use super::scene::{PathView, Scene, SceneShape};

/// Length of the path animation in seconds; keyframes are evenly spaced.
pub const ANIMATION_SECONDS: f32 = 6.0;
/// Name of the node that holds the world's links.
pub const WORLD_NODE: &str = "world";
/// Name of the scene's top node, which turns the planner's z-up frame into
/// glTF's y-up convention (viewers then show z up); the "world" node and the
/// robot root node are its children, so both keep world-frame coordinates.
pub const Z_UP_NODE: &str = "z_up";

const GLB_MAGIC: &[u8; 4] = b"glTF";
const CHUNK_JSON: u32 = 0x4E4F_534A;
const CHUNK_BIN: u32 = 0x004E_4942;

fn srgb_to_linear(c: u8) -> f32 {
    let c = f32::from(c) / 255.0;
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// Binary data being collected, and the document that describes it.
struct Builder {
    root: Root,
    bin: Vec<u8>,
    materials: BTreeMap<u8, Index<json::Material>>,
}

impl Builder {
    fn view(&mut self, bytes: &[u8], target: Option<Target>) -> Index<json::buffer::View> {
        self.bin.resize(self.bin.len().next_multiple_of(4), 0);
        let offset = self.bin.len();
        self.bin.extend_from_slice(bytes);
        self.root.push(json::buffer::View {
            buffer: Index::new(0),
            byte_length: USize64::from(bytes.len()),
            byte_offset: Some(USize64::from(offset)),
            byte_stride: None,
            name: None,
            target: target.map(Checked::Valid),
            extensions: None,
            extras: Default::default(),
        })
    }

    #[allow(clippy::too_many_arguments)]
    fn accessor(
        &mut self,
        bytes: &[u8],
        target: Option<Target>,
        count: usize,
        component: ComponentType,
        type_: Type,
        bounds: Option<(Vec<f32>, Vec<f32>)>,
        name: &str,
    ) -> Index<json::Accessor> {
        let view = self.view(bytes, target);
        let (min, max) = match bounds {
            Some((lo, hi)) => (Some(json::Value::from(lo)), Some(json::Value::from(hi))),
            None => (None, None),
        };
        self.root.push(json::Accessor {
            buffer_view: Some(view),
            byte_offset: None,
            count: USize64::from(count),
            component_type: Checked::Valid(GenericComponentType(component)),
            extensions: None,
            extras: Default::default(),
            type_: Checked::Valid(type_),
            min,
            max,
            name: Some(name.to_string()),
            normalized: false,
            sparse: None,
        })
    }

    /// Vec3 float accessor with min/max.
    fn vec3(
        &mut self,
        data: &[[f32; 3]],
        target: Option<Target>,
        name: &str,
    ) -> Index<json::Accessor> {
        let mut lo = [f32::INFINITY; 3];
        let mut hi = [f32::NEG_INFINITY; 3];
        for v in data {
            for k in 0..3 {
                lo[k] = lo[k].min(v[k]);
                hi[k] = hi[k].max(v[k]);
            }
        }
        let bytes: Vec<u8> = data
            .iter()
            .flatten()
            .flat_map(|f| f.to_le_bytes())
            .collect();
        self.accessor(
            &bytes,
            target,
            data.len(),
            ComponentType::F32,
            Type::Vec3,
            Some((lo.to_vec(), hi.to_vec())),
            name,
        )
    }

    fn material(&mut self, role: Role) -> Index<json::Material> {
        let key = role as u8;
        if let Some(ix) = self.materials.get(&key) {
            return *ix;
        }
        let (r, g, b) = role.rgb();
        let (alpha, mode, metallic, roughness) = match role {
            Role::Case => (0.35, AlphaMode::Blend, 0.2, 0.6),
            Role::Shaft => (1.0, AlphaMode::Opaque, 0.6, 0.45),
            Role::WorldOther => (1.0, AlphaMode::Opaque, 0.3, 0.6),
            Role::Robot => (1.0, AlphaMode::Opaque, 0.5, 0.4),
        };
        let ix = self.root.push(json::Material {
            alpha_cutoff: None,
            alpha_mode: Checked::Valid(mode),
            double_sided: role == Role::Case,
            name: Some(role.label().to_string()),
            pbr_metallic_roughness: PbrMetallicRoughness {
                base_color_factor: PbrBaseColorFactor([
                    srgb_to_linear(r),
                    srgb_to_linear(g),
                    srgb_to_linear(b),
                    alpha,
                ]),
                metallic_factor: StrengthFactor(metallic),
                roughness_factor: StrengthFactor(roughness),
                ..Default::default()
            },
            ..Default::default()
        });
        self.materials.insert(key, ix);
        ix
    }

    /// One triangle mesh of all of a link's faces (already in the frame of
    /// the link's parent node).
    fn mesh(
        &mut self,
        name: &str,
        role: Role,
        faces: &[Face],
    ) -> Result<Index<json::Mesh>, String> {
        let mut positions: Vec<[f32; 3]> = Vec::new();
        let mut normals: Vec<[f32; 3]> = Vec::new();
        let mut indices: Vec<u32> = Vec::new();
        for f in faces {
            let base = u32::try_from(positions.len())
                .map_err(|_| format!("link {name:?} has too many vertices"))?;
            for (p, n) in f.verts.iter().zip(&f.normals) {
                positions.push([p.x as f32, p.y as f32, p.z as f32]);
                let n = n.cast::<f32>();
                let n = n.try_normalize(1e-6).unwrap_or(nalgebra::Vector3::z());
                normals.push([n.x, n.y, n.z]);
            }
            let m = f.verts.len().min(f.normals.len()) as u32;
            for i in 1..m.saturating_sub(1) {
                indices.extend([base, base + i, base + i + 1]);
            }
        }
        let pos = self.vec3(
            &positions,
            Some(Target::ArrayBuffer),
            &format!("{name} positions"),
        );
        let nor = self.vec3(
            &normals,
            Some(Target::ArrayBuffer),
            &format!("{name} normals"),
        );
        let idx_bytes: Vec<u8> = indices.iter().flat_map(|i| i.to_le_bytes()).collect();
        let idx = self.accessor(
            &idx_bytes,
            Some(Target::ElementArrayBuffer),
            indices.len(),
            ComponentType::U32,
            Type::Scalar,
            None,
            &format!("{name} indices"),
        );
        let material = self.material(role);
        let attributes = BTreeMap::from([
            (Checked::Valid(Semantic::Positions), pos),
            (Checked::Valid(Semantic::Normals), nor),
        ]);
        Ok(self.root.push(json::Mesh {
            extensions: None,
            extras: Default::default(),
            name: Some(name.to_string()),
            primitives: vec![json::mesh::Primitive {
                attributes,
                extensions: None,
                extras: Default::default(),
                indices: Some(idx),
                material: Some(material),
                mode: Checked::Valid(Mode::Triangles),
                targets: None,
            }],
            weights: None,
        }))
    }
}

fn node(name: &str) -> json::Node {
    json::Node {
        name: Some(name.to_string()),
        ..Default::default()
    }
}

/// Shapes grouped by link, in order of first appearance.
fn by_link(shapes: &[SceneShape]) -> Vec<(&str, Vec<&SceneShape>)> {
    let mut out: Vec<(&str, Vec<&SceneShape>)> = Vec::new();
    for s in shapes {
        match out.iter_mut().find(|(l, _)| *l == s.link) {
            Some((_, list)) => list.push(s),
            None => out.push((s.link.as_str(), vec![s])),
        }
    }
    out
}

/// Adds one node per link under a new parent node named `parent_name`. A
/// link with the parent's own name puts its mesh on the parent itself.
fn link_nodes(
    b: &mut Builder,
    shapes: &[SceneShape],
    robot: bool,
    parent_name: &str,
) -> Result<Index<json::Node>, VizError> {
    let mut children = Vec::new();
    let mut own_mesh = None;
    for (link, list) in by_link(shapes) {
        let role = Role::of(link, robot);
        let mut faces = Vec::new();
        for s in list {
            faces.extend(mesh::tessellate(s, GLTF_DETAIL)?);
        }
        let m = b
            .mesh(link, role, &faces)
            .map_err(|message| VizError::Gltf {
                path: Default::default(),
                message,
            })?;
        if link == parent_name {
            own_mesh = Some(m);
        } else {
            let mut n = node(link);
            n.mesh = Some(m);
            children.push(b.root.push(n));
        }
    }
    let mut parent = node(parent_name);
    parent.mesh = own_mesh;
    parent.children = (!children.is_empty()).then_some(children);
    Ok(b.root.push(parent))
}

/// Builds the glTF document and its binary buffer.
fn build(scene: &Scene, path: &PathView) -> Result<(Root, Vec<u8>), VizError> {
    let mut b = Builder {
        root: Root {
            asset: json::Asset {
                generator: Some(format!("rrt-planner viz {}", env!("CARGO_PKG_VERSION"))),
                ..Default::default()
            },
            ..Default::default()
        },
        bin: Vec::new(),
        materials: BTreeMap::new(),
    };

    let world = link_nodes(&mut b, &scene.world, false, WORLD_NODE)?;
    let robot = link_nodes(&mut b, &scene.robot, true, &scene.robot_root)?;

    // Keyframes: translation and rotation of the root link, rotations kept
    // on one hemisphere so linear interpolation takes the short way.
    let n = path.poses.len();
    let mut times = Vec::with_capacity(n);
    let mut translations = Vec::with_capacity(n);
    let mut rotations: Vec<[f32; 4]> = Vec::with_capacity(n);
    for (i, pose) in path.poses.iter().enumerate() {
        let t = if n > 1 {
            ANIMATION_SECONDS * i as f32 / (n - 1) as f32
        } else {
            0.0
        };
        times.push(t);
        let v = pose.translation.vector.cast::<f32>();
        translations.push([v.x, v.y, v.z]);
        let q: Vector4<f64> = pose.rotation.coords;
        let mut q = q.cast::<f32>();
        q = q
            .try_normalize(1e-6)
            .unwrap_or(Vector4::new(0.0, 0.0, 0.0, 1.0));
        if let Some(prev) = rotations.last()
            && Vector4::from(*prev).dot(&q) < 0.0
        {
            q = -q;
        }
        rotations.push([q.x, q.y, q.z, q.w]);
    }
    if let (Some(t0), Some(r0)) = (translations.first(), rotations.first()) {
        let root_node = &mut b.root.nodes[robot.value()];
        root_node.translation = Some(*t0);
        root_node.rotation = Some(json::scene::UnitQuaternion(*r0));
    }

    let (tmin, tmax) = (
        times.first().copied().unwrap_or(0.0),
        times.last().copied().unwrap_or(0.0),
    );
    let time_bytes: Vec<u8> = times.iter().flat_map(|t| t.to_le_bytes()).collect();
    let input = b.accessor(
        &time_bytes,
        None,
        n,
        ComponentType::F32,
        Type::Scalar,
        Some((vec![tmin], vec![tmax])),
        "path times",
    );
    // Both outputs are f32 arrays, one item per path pose.
    let mut output = |items: Vec<u8>, kind: Type, name: &str| {
        b.accessor(&items, None, n, ComponentType::F32, kind, None, name)
    };
    let trans_out = output(f32_bytes(&translations), Type::Vec3, "path translations");
    let rot_out = output(f32_bytes(&rotations), Type::Vec4, "path rotations");
    let sampler = |input, output| json::animation::Sampler {
        extensions: None,
        extras: Default::default(),
        input,
        interpolation: Checked::Valid(Interpolation::Linear),
        output,
    };
    let channel = |s: u32, property| json::animation::Channel {
        sampler: Index::new(s),
        target: json::animation::Target {
            extensions: None,
            extras: Default::default(),
            node: robot,
            path: Checked::Valid(property),
        },
        extensions: None,
        extras: Default::default(),
    };
    b.root.push(json::Animation {
        extensions: None,
        extras: Default::default(),
        channels: vec![
            channel(0, Property::Translation),
            channel(1, Property::Rotation),
        ],
        name: Some("path".to_string()),
        samplers: vec![sampler(input, trans_out), sampler(input, rot_out)],
    });

    // -90 degrees about x: world z becomes glTF y, world y becomes -z.
    let h = std::f32::consts::FRAC_1_SQRT_2;
    let mut z_up = node(Z_UP_NODE);
    z_up.rotation = Some(json::scene::UnitQuaternion([-h, 0.0, 0.0, h]));
    z_up.children = Some(vec![world, robot]);
    let z_up = b.root.push(z_up);
    let scene_ix = b.root.push(json::Scene {
        extensions: None,
        extras: Default::default(),
        name: Some("scene".to_string()),
        nodes: vec![z_up],
    });
    b.root.scene = Some(scene_ix);
    b.bin.resize(b.bin.len().next_multiple_of(4), 0);
    let len = b.bin.len();
    b.root.push(json::Buffer {
        byte_length: USize64::from(len),
        name: None,
        uri: None,
        extensions: None,
        extras: Default::default(),
    });
    Ok((b.root, b.bin))
}

/// Frames a JSON document and binary buffer as a GLB file.
fn glb_bytes(json_doc: Vec<u8>, bin: Vec<u8>) -> Result<Vec<u8>, String> {
    let mut json_chunk = json_doc;
    json_chunk.resize(json_chunk.len().next_multiple_of(4), b' ');
    let mut bin_chunk = bin;
    bin_chunk.resize(bin_chunk.len().next_multiple_of(4), 0);
    let too_big = || "the scene is too large for a GLB file (4 GiB)".to_string();
    let json_len = u32::try_from(json_chunk.len()).map_err(|_| too_big())?;
    let bin_len = u32::try_from(bin_chunk.len()).map_err(|_| too_big())?;
    let total = 12u64
        + 8
        + u64::from(json_len)
        + if bin_len > 0 {
            8 + u64::from(bin_len)
        } else {
            0
        };
    let total = u32::try_from(total).map_err(|_| too_big())?;
    let mut out = Vec::with_capacity(total as usize);
    out.extend_from_slice(GLB_MAGIC);
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&total.to_le_bytes());
    out.extend_from_slice(&json_len.to_le_bytes());
    out.extend_from_slice(&CHUNK_JSON.to_le_bytes());
    out.extend_from_slice(&json_chunk);
    if bin_len > 0 {
        out.extend_from_slice(&bin_len.to_le_bytes());
        out.extend_from_slice(&CHUNK_BIN.to_le_bytes());
        out.extend_from_slice(&bin_chunk);
    }
    Ok(out)
}

/// Binary glTF 2.0 (.glb): world and robot shapes as triangle meshes, one
/// node per link (world links under a node "world", robot links under a
/// node named `scene.robot_root`, both under a z-up to y-up node "z_up"),
/// materials per kind of part, and one animation "path" moving the robot
/// root node along the path (translation and rotation, LINEAR, keyframes
/// evenly spaced over 6 s).
pub fn write_glb(file: &Path, scene: &Scene, path: &PathView) -> Result<(), VizError> {
    if path.poses.is_empty() {
        return Err(VizError::EmptyPath {
            path: file.to_path_buf(),
        });
    }
    let gltf_err = |message: String| VizError::Gltf {
        path: file.to_path_buf(),
        message,
    };
    let (root, bin) = build(scene, path).map_err(|e| match e {
        VizError::Gltf { message, .. } => gltf_err(message),
        other => other,
    })?;
    let doc = json::serialize::to_vec(&root).map_err(|e| gltf_err(e.to_string()))?;
    let bytes = glb_bytes(doc, bin).map_err(gltf_err)?;
    std::fs::write(file, bytes).map_err(|source| VizError::Io {
        path: file.to_path_buf(),
        source,
    })
}

/// Little-endian bytes of rows of f32, as glTF buffers hold them.
fn f32_bytes<const N: usize>(rows: &[[f32; N]]) -> Vec<u8> {
    rows.iter()
        .flatten()
        .flat_map(|f| f.to_le_bytes())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::viz::test_scene;

    #[test]
    fn glb_parses_with_nodes_materials_and_animation() {
        let dir = tempfile::tempdir().expect("tempdir");
        let file = dir.path().join("scene.glb");
        let scene = test_scene::scene();
        let path = test_scene::path();
        write_glb(&file, &scene, &path).expect("glb");
        let bytes = std::fs::read(&file).expect("read");
        assert_eq!(&bytes[0..4], b"glTF");
        assert_eq!(bytes.len() % 4, 0);
        assert_eq!(
            u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]) as usize,
            bytes.len()
        );

        let doc = ::gltf::Gltf::from_slice(&bytes).expect("valid glTF");
        let names: Vec<&str> = doc.nodes().filter_map(|n| n.name()).collect();
        for s in scene.world.iter().chain(&scene.robot) {
            assert!(names.contains(&s.link.as_str()), "no node {}", s.link);
        }
        assert!(names.contains(&"world"));
        let root = doc
            .nodes()
            .find(|n| n.name() == Some(scene.robot_root.as_str()))
            .expect("robot root node");
        assert_eq!(root.children().count(), 2);
        let world = doc
            .nodes()
            .find(|n| n.name() == Some("world"))
            .expect("world");
        assert_eq!(world.children().count(), scene.world.len());
        let top: Vec<_> = doc.default_scene().expect("scene").nodes().collect();
        assert_eq!(top.len(), 1);
        assert_eq!(top[0].name(), Some(Z_UP_NODE));
        let under: Vec<_> = top[0].children().map(|n| n.index()).collect();
        assert_eq!(under, vec![world.index(), root.index()]);

        let anims: Vec<_> = doc.animations().collect();
        assert_eq!(anims.len(), 1);
        let channels: Vec<_> = anims[0].channels().collect();
        assert_eq!(channels.len(), 2);
        let mut props = Vec::new();
        for c in &channels {
            assert_eq!(c.target().node().index(), root.index());
            assert_eq!(
                c.sampler().interpolation(),
                ::gltf::animation::Interpolation::Linear
            );
            assert_eq!(c.sampler().input().count(), path.poses.len());
            assert_eq!(c.sampler().output().count(), path.poses.len());
            props.push(c.target().property());
        }
        assert!(props.contains(&::gltf::animation::Property::Translation));
        assert!(props.contains(&::gltf::animation::Property::Rotation));

        // Decode the buffers and check the data itself.
        let (doc, buffers, _) = ::gltf::import_slice(&bytes).expect("import");
        let mut triangles = 0;
        for m in doc.meshes() {
            for p in m.primitives() {
                let r = p.reader(|b| Some(&buffers[b.index()]));
                let n: Vec<_> = r.read_normals().expect("normals").collect();
                assert!(n.iter().all(|v| {
                    ((v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt() - 1.0).abs() < 1e-4
                }));
                triangles += r.read_indices().expect("indices").into_u32().count() / 3;
                assert!(p.material().pbr_metallic_roughness().base_color_factor()[3] > 0.0);
            }
        }
        // 5 boxes (12 each) + 3 cylinders of 48 segments (4 * 48 - 4 each).
        assert_eq!(triangles, 5 * 12 + 3 * (4 * 48 - 4));
        let ch = doc
            .animations()
            .next()
            .expect("animation")
            .channels()
            .collect::<Vec<_>>();
        for c in ch {
            let r = c.reader(|b| Some(&buffers[b.index()]));
            let times: Vec<f32> = r.read_inputs().expect("times").collect();
            assert!(times.windows(2).all(|w| w[1] > w[0]));
            assert_eq!(times.last().copied(), Some(ANIMATION_SECONDS));
            if let Some(::gltf::animation::util::ReadOutputs::Rotations(rot)) = r.read_outputs() {
                let q: Vec<[f32; 4]> = rot.into_f32().collect();
                for w in q.windows(2) {
                    let d: f32 = (0..4).map(|k| w[0][k] * w[1][k]).sum();
                    assert!(d >= 0.0);
                }
            }
        }
        if let Ok(keep) = std::env::var("VIZ_KEEP") {
            let _ = std::fs::create_dir_all(&keep);
            let _ = std::fs::copy(&file, Path::new(&keep).join("scene.glb"));
        }
    }

    #[test]
    fn quaternions_stay_on_one_hemisphere() {
        // Poses whose stored quaternions flip sign between neighbours.
        let scene = test_scene::scene();
        let q = nalgebra::UnitQuaternion::from_euler_angles(0.0, 0.0, 3.0);
        let flipped = nalgebra::UnitQuaternion::new_unchecked(-q.into_inner());
        let poses = vec![
            nalgebra::Isometry3::from_parts(nalgebra::Translation3::identity(), q),
            nalgebra::Isometry3::from_parts(nalgebra::Translation3::new(0.0, 0.0, 0.1), flipped),
        ];
        let (root, bin) = build(&scene, &PathView { poses }).expect("build");
        let acc = root
            .accessors
            .iter()
            .position(|a| a.name.as_deref() == Some("path rotations"))
            .expect("rotation accessor");
        let view = root.accessors[acc].buffer_view.expect("view").value();
        let off = root.buffer_views[view]
            .byte_offset
            .map(|o| o.0 as usize)
            .unwrap_or(0);
        let f = |i: usize| {
            let b = &bin[off + 4 * i..off + 4 * i + 4];
            f32::from_le_bytes([b[0], b[1], b[2], b[3]])
        };
        let dot: f32 = (0..4).map(|k| f(k) * f(4 + k)).sum();
        assert!(dot > 0.99, "dot {dot}");
    }

    #[test]
    fn glb_with_spheres_own_links_and_one_pose() {
        use crate::geometry::Geometry;
        let mut scene = test_scene::scene();
        let ball = |link: &str| SceneShape {
            link: link.to_string(),
            geometry: Geometry::Sphere { radius: 0.02 },
            pose: nalgebra::Isometry3::translation(0.0, 0.0, 0.2),
        };
        scene.world.push(ball("world"));
        scene.world.push(ball("fixture_ball"));
        scene.robot.push(ball("part_root"));
        let path = PathView {
            poses: vec![test_scene::path().poses[3]],
        };
        let dir = tempfile::tempdir().expect("tempdir");
        let file = dir.path().join("one.glb");
        write_glb(&file, &scene, &path).expect("glb");
        let bytes = std::fs::read(&file).expect("read");
        let doc = ::gltf::Gltf::from_slice(&bytes).expect("valid glTF");
        let named = |name: &str| doc.nodes().filter(|n| n.name() == Some(name)).count();
        // The root link's and the world link's shapes sit on the parent
        // nodes themselves.
        assert_eq!(named("part_root"), 1);
        assert_eq!(named("world"), 1);
        assert_eq!(named("fixture_ball"), 1);
        let root = doc
            .nodes()
            .find(|n| n.name() == Some("part_root"))
            .expect("root");
        assert!(root.mesh().is_some());
        let (t, r, _) = root.transform().decomposed();
        let p = path.poses[0];
        assert!((t[2] - p.translation.z as f32).abs() < 1e-6);
        assert!((r[3] - p.rotation.w as f32).abs() < 1e-6);
        let anim = doc.animations().next().expect("animation");
        for c in anim.channels() {
            assert_eq!(c.sampler().input().count(), 1);
        }
        if let Ok(keep) = std::env::var("VIZ_KEEP") {
            let _ = std::fs::create_dir_all(&keep);
            let _ = std::fs::copy(&file, Path::new(&keep).join("one_pose.glb"));
        }
    }

    #[test]
    fn glb_needs_a_path() {
        let dir = tempfile::tempdir().expect("tempdir");
        let err = write_glb(
            &dir.path().join("x.glb"),
            &test_scene::scene(),
            &PathView { poses: Vec::new() },
        )
        .expect_err("no poses");
        assert!(matches!(err, VizError::EmptyPath { .. }));
    }
}
