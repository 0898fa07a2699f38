//! The glTF document being assembled: binary data appended view by view,
//! accessors over it, materials shared by colour, and triangle meshes made
//! from tessellated faces.

use std::collections::BTreeMap;

use gltf_json as json;
use json::accessor::{ComponentType, GenericComponentType, Type};
use json::buffer::Target;
use json::material::{AlphaMode, PbrBaseColorFactor, PbrMetallicRoughness, StrengthFactor};
use json::mesh::{Mode, Semantic};
use json::validation::{Checked, USize64};
use json::{Index, Root};

use crate::viz::scene::Material;
use crate::viz::tessellate::Face;

fn srgb_to_linear(c: u8) -> f32 {
    let c = f32::from(c) / 255.0;
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// What makes two glTF materials the same: robot or world, sRGB colour and
/// opacity in 8 bits, and the legend name.
type MaterialKey = (bool, [u8; 4], String);

/// Binary data being collected, and the document that describes it.
pub(crate) struct Document {
    pub root: Root,
    pub bin: Vec<u8>,
    materials: BTreeMap<MaterialKey, Index<json::Material>>,
}

impl Document {
    pub fn new(root: Root) -> Document {
        Document {
            root,
            bin: Vec::new(),
            materials: BTreeMap::new(),
        }
    }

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
    pub fn accessor(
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
        self.accessor(
            &f32_bytes(data),
            target,
            data.len(),
            ComponentType::F32,
            Type::Vec3,
            Some((lo.to_vec(), hi.to_vec())),
            name,
        )
    }

    /// The glTF material of a scene material, made once per distinct one.
    /// Translucent materials blend and show their inner faces.
    fn material(&mut self, m: &Material, robot: bool) -> Index<json::Material> {
        let (r, g, b) = m.rgb8();
        let alpha = m.alpha();
        let name = m
            .name
            .clone()
            .unwrap_or_else(|| if robot { "robot" } else { "world" }.to_string());
        let key = (
            robot,
            [r, g, b, (alpha * 255.0).round() as u8],
            name.clone(),
        );
        if let Some(ix) = self.materials.get(&key) {
            return *ix;
        }
        let translucent = alpha < 1.0;
        let (metallic, roughness) = if robot { (0.5, 0.4) } else { (0.3, 0.6) };
        let ix = self.root.push(json::Material {
            alpha_cutoff: None,
            alpha_mode: Checked::Valid(if translucent {
                AlphaMode::Blend
            } else {
                AlphaMode::Opaque
            }),
            double_sided: translucent,
            name: Some(name),
            pbr_metallic_roughness: PbrMetallicRoughness {
                base_color_factor: PbrBaseColorFactor([
                    srgb_to_linear(r),
                    srgb_to_linear(g),
                    srgb_to_linear(b),
                    alpha as f32,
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

    /// One triangle-list primitive of faces (already in the frame of the
    /// node that will hold the mesh) in one material.
    pub fn primitive(
        &mut self,
        name: &str,
        faces: &[Face],
        material: &Material,
        robot: bool,
    ) -> Result<json::mesh::Primitive, String> {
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
        let material = self.material(material, robot);
        let attributes = BTreeMap::from([
            (Checked::Valid(Semantic::Positions), pos),
            (Checked::Valid(Semantic::Normals), nor),
        ]);
        Ok(json::mesh::Primitive {
            attributes,
            extensions: None,
            extras: Default::default(),
            indices: Some(idx),
            material: Some(material),
            mode: Checked::Valid(Mode::Triangles),
            targets: None,
        })
    }
}

/// Little-endian bytes of rows of f32, as glTF buffers hold them.
pub(crate) fn f32_bytes<const N: usize>(rows: &[[f32; N]]) -> Vec<u8> {
    rows.iter()
        .flatten()
        .flat_map(|f| f.to_le_bytes())
        .collect()
}
