//! A pass over the URDF text before urdf-rs reads it. urdf-rs fails the
//! whole file on a visual it cannot represent (an unknown geometry element,
//! a `<texture/>` without filename) with a message that names no element;
//! but visuals only colour pictures, never the plan. So such visuals and
//! textures are cut out with a one-line warning each, and an unknown
//! *collision* geometry becomes an error that names its link.

use std::borrow::Cow;
use std::ops::Range;
use std::path::Path;

use roxmltree::{Document, Node, ParsingOptions};

use crate::error::UrdfError;

const GEOMETRIES: [&str; 5] = ["box", "cylinder", "sphere", "mesh", "capsule"];

/// The text urdf-rs should read, and the warnings for what was cut.
pub(super) fn clean<'t>(
    text: &'t str,
    path: &Path,
) -> Result<(Cow<'t, str>, Vec<String>), UrdfError> {
    let options = ParsingOptions {
        allow_dtd: true,
        ..ParsingOptions::default()
    };
    // Malformed XML is urdf-rs's to report, as before.
    let Ok(doc) = Document::parse_with_options(text, options) else {
        return Ok((Cow::Borrowed(text), Vec::new()));
    };
    let mut cut = Vec::new();
    let mut warnings = Vec::new();
    let mut warn = |what: String| warnings.push(format!("{}: {what}", path.display()));
    let robot = doc.root_element();
    for material in elements(robot, "material") {
        for texture in textures_without_file(material) {
            warn(format!(
                "material '{}': <texture> has no filename; ignored",
                material.attribute("name").unwrap_or("")
            ));
            cut.push(texture.range());
        }
    }
    for link in elements(robot, "link") {
        let name = link.attribute("name").unwrap_or("");
        for visual in elements(link, "visual") {
            if let Some(problem) = visual_problem(visual) {
                warn(format!(
                    "link '{name}': {problem}; the visual is ignored (visuals do not affect planning)"
                ));
                cut.push(visual.range());
                continue;
            }
            for material in elements(visual, "material") {
                for texture in textures_without_file(material) {
                    warn(format!(
                        "link '{name}': visual material's <texture> has no filename; ignored"
                    ));
                    cut.push(texture.range());
                }
            }
        }
        for collision in elements(link, "collision") {
            if let Some(kind) = shape(collision)
                .map(|s| s.tag_name().name())
                .filter(|k| !GEOMETRIES.contains(k))
            {
                return Err(UrdfError::UnsupportedGeometry {
                    path: path.to_path_buf(),
                    link: name.to_string(),
                    kind: kind.to_string(),
                });
            }
        }
    }
    if cut.is_empty() {
        return Ok((Cow::Borrowed(text), warnings));
    }
    Ok((Cow::Owned(without(text, cut)), warnings))
}

fn visual_problem(visual: Node) -> Option<String> {
    let Some(shape) = shape(visual) else {
        return Some("<visual> has no geometry".into());
    };
    let kind = shape.tag_name().name();
    if !GEOMETRIES.contains(&kind) {
        return Some(format!("visual geometry <{kind}> is unsupported"));
    }
    if kind == "mesh" && shape.attribute("filename").is_none() {
        return Some("visual <mesh> has no filename".into());
    }
    None
}

/// The first element inside `<geometry>`.
fn shape<'a, 'i>(element: Node<'a, 'i>) -> Option<Node<'a, 'i>> {
    elements(element, "geometry")
        .next()?
        .children()
        .find(Node::is_element)
}

fn textures_without_file<'a, 'i>(material: Node<'a, 'i>) -> impl Iterator<Item = Node<'a, 'i>> {
    elements(material, "texture").filter(|t| t.attribute("filename").is_none())
}

fn elements<'a, 'i>(node: Node<'a, 'i>, name: &'static str) -> impl Iterator<Item = Node<'a, 'i>> {
    node.children().filter(move |n| n.has_tag_name(name))
}

/// `text` without the byte ranges `cut` (a range inside another is
/// covered by it).
fn without(text: &str, mut cut: Vec<Range<usize>>) -> String {
    cut.sort_by_key(|r| r.start);
    let mut out = String::with_capacity(text.len());
    let mut at = 0;
    for r in cut {
        if r.start < at {
            continue;
        }
        out.push_str(&text[at..r.start]);
        at = r.end;
    }
    out.push_str(&text[at..]);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const URDF: &str = r#"<robot name="r">
  <material name="skin"><texture/></material>
  <link name="a">
    <visual><geometry><cone radius="1" length="2"/></geometry></visual>
    <visual>
      <geometry><box size="1 1 1"/></geometry>
      <material name="m"><texture/></material>
    </visual>
    <collision><geometry><box size="1 1 1"/></geometry></collision>
  </link>
</robot>"#;

    #[test]
    fn cuts_bad_visuals_and_textures_with_one_warning_each() {
        let (text, warnings) = clean(URDF, Path::new("r.urdf")).unwrap();
        assert!(!text.contains("cone") && !text.contains("texture"));
        assert!(text.contains(r#"<box size="1 1 1"/>"#));
        assert_eq!(warnings.len(), 3, "{warnings:?}");
        assert!(warnings.iter().all(|w| w.starts_with("r.urdf: ")));
        assert!(
            warnings
                .iter()
                .any(|w| w.contains("link 'a'") && w.contains("<cone>"))
        );
        assert!(warnings.iter().any(|w| w.contains("material 'skin'")));
    }

    #[test]
    fn unknown_collision_geometry_is_an_error_naming_the_link() {
        let text = URDF.replace(
            r#"<collision><geometry><box size="1 1 1"/>"#,
            r#"<collision><geometry><cone radius="1" length="2"/>"#,
        );
        match clean(&text, Path::new("r.urdf")) {
            Err(UrdfError::UnsupportedGeometry { link, kind, .. }) => {
                assert_eq!((link.as_str(), kind.as_str()), ("a", "cone"));
            }
            other => panic!("expected UnsupportedGeometry, got {other:?}"),
        }
    }

    #[test]
    fn clean_text_is_passed_through_unchanged() {
        let text = r#"<robot name="r"><link name="a"/></robot>"#;
        let (out, warnings) = clean(text, Path::new("r.urdf")).unwrap();
        assert!(matches!(out, Cow::Borrowed(_)));
        assert!(warnings.is_empty());
    }
}
