//! Every picture output, written for a real planned problem.

use std::path::Path;

use assert_cmd::Command;

#[test]
fn plot_animate_gltf_and_tree_outputs_are_written_and_well_formed() {
    let dir = tempfile::tempdir().expect("tempdir");
    let figs = dir.path().join("figs/nested");
    let gif = dir.path().join("anim/extraction.gif");
    let glb = dir.path().join("sm465.glb");
    let tree = dir.path().join("tree.csv");
    Command::cargo_bin("rrt-planner")
        .expect("binary")
        .args([
            "--robot",
            "urdf/mainshaft.urdf",
            "--world",
            "urdf/case.urdf",
            "--seed",
            "2",
            "--quiet",
        ])
        .arg("--plot")
        .arg(&figs)
        .arg("--animate")
        .arg(&gif)
        .args(["--animate-frames", "60", "--animate-view", "yz"])
        .arg("--gltf")
        .arg(&glb)
        .arg("--tree")
        .arg(&tree)
        .assert()
        .success();

    for name in ["tree_iso", "tree_yz", "path_iso", "path_yz"] {
        let png = image::open(figs.join(format!("{name}.png")))
            .expect("png decodes")
            .to_rgb8();
        assert_eq!(png.dimensions(), (1200, 900));
        let count = |pred: &dyn Fn(i32, i32, i32) -> bool| {
            png.pixels()
                .filter(|p| pred(i32::from(p[0]), i32::from(p[1]), i32::from(p[2])))
                .count()
        };
        // The translucent grey case, the amber countershaft, the blue part.
        let grey =
            count(&|r, g, b| (r.max(g).max(b) - r.min(g).min(b)) <= 8 && (70..=215).contains(&r));
        let amber = count(&|r, g, b| r >= g && g > b + 5 && r - b > 40);
        let blue = count(&|r, _, b| b > r + 30 && b > 100);
        assert!(
            grey > 10_000 && amber > 1_000 && blue > 1_000,
            "{name}: grey {grey}, amber {amber}, blue {blue}"
        );
        if name.starts_with("path") {
            let red = count(&|r, g, b| r > 170 && g < 80 && b < 110 && r - b > 100);
            assert!(red > 300, "{name}: {red} path pixels");
        } else {
            let green = count(&|r, g, b| g > 130 && r < 60 && b < 60);
            assert!(green > 100, "{name}: {green} sample pixels");
        }
        let svg = std::fs::read_to_string(figs.join(format!("{name}.svg"))).expect("svg");
        assert!(
            svg.starts_with("<svg") || svg.contains("<svg"),
            "{name}.svg is SVG"
        );
        // The legend names the URDFs' materials.
        for label in ["case", "countershaft", "mainshaft at start"] {
            assert!(
                svg.contains(&format!("\n{label}\n")),
                "{name}.svg has no legend line {label:?}"
            );
        }
    }

    let file = std::fs::File::open(&gif).expect("gif");
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::Indexed);
    let mut decoder = options.read_info(file).expect("gif header");
    let mut frames = 0;
    while decoder.read_next_frame().expect("frame").is_some() {
        frames += 1;
    }
    assert_eq!(frames, 60);

    let doc = gltf::Gltf::open(&glb).expect("glb parses");
    let names: Vec<&str> = doc.nodes().filter_map(|n| n.name()).collect();
    for link in [
        "mainshaft",
        "mainshaft_gear_2",
        "countershaft_gear_4",
        "rear_wall_top_bar",
    ] {
        assert!(names.contains(&link), "node {link} missing from {names:?}");
    }
    let anim = doc.animations().next().expect("one animation");
    let paths: Vec<_> = anim
        .channels()
        .map(|c| {
            (
                c.target().node().name().map(String::from),
                c.target().property(),
            )
        })
        .collect();
    assert!(paths.contains(&(
        Some("mainshaft".into()),
        gltf::animation::Property::Translation
    )));
    assert!(paths.contains(&(
        Some("mainshaft".into()),
        gltf::animation::Property::Rotation
    )));

    let rows = std::fs::read_to_string(&tree).expect("tree csv");
    let mut lines = rows.lines();
    assert_eq!(lines.next(), Some("id,parent,tree,x,y,z,qx,qy,qz,qw"));
    let trees: std::collections::HashSet<&str> = lines
        .map(|l| l.split(',').nth(2).expect("tree id"))
        .collect();
    assert_eq!(trees.len(), 2, "rrt-connect writes both trees");
}

/// Runs the planner with seed 3 and writes a glTF scene to `file`.
fn write_scene(file: &Path) {
    Command::cargo_bin("rrt-planner")
        .expect("binary")
        .args([
            "--robot",
            "urdf/mainshaft.urdf",
            "--world",
            "urdf/case.urdf",
            "--seed",
            "3",
            "--quiet",
        ])
        .arg("--gltf")
        .arg(file)
        .assert()
        .success();
}

#[test]
fn the_same_seed_gives_the_same_gltf_bytes() {
    let dir = tempfile::tempdir().expect("tempdir");
    let (a, b) = (dir.path().join("a.glb"), dir.path().join("b.glb"));
    write_scene(&a);
    write_scene(&b);
    let (a, b) = (std::fs::read(a).expect("a"), std::fs::read(b).expect("b"));
    assert!(a == b, "two runs wrote different scenes");
    // The colours are the URDF materials': grey translucent case, amber
    // countershaft, steel-blue mainshaft.
    let doc = gltf::Gltf::from_slice(&a).expect("glb parses");
    let colour = |name: &str| {
        let m = doc
            .materials()
            .find(|m| m.name() == Some(name))
            .unwrap_or_else(|| panic!("no material {name}"));
        m.pbr_metallic_roughness().base_color_factor()
    };
    assert!((colour("case")[3] - 0.5).abs() < 1e-3);
    let amber = colour("countershaft");
    assert!(amber[0] > amber[1] && amber[1] > amber[2] && amber[3] == 1.0);
    let blue = colour("mainshaft");
    assert!(blue[2] > blue[1] && blue[1] > blue[0]);
}

/// Same seed and flags, byte-identical files: every output of the planning
/// command (figures, GIF, glTF, tree and path CSV) from two runs.
#[test]
fn the_same_seed_gives_byte_identical_outputs() {
    let dir = tempfile::tempdir().expect("tempdir");
    let run = |name: &str| {
        let out = dir.path().join(name);
        Command::cargo_bin("rrt-planner")
            .expect("binary")
            .args([
                "--robot",
                "urdf/mainshaft.urdf",
                "--world",
                "urdf/case.urdf",
            ])
            .args(["--seed", "4", "--quiet", "--animate-frames", "60"])
            .arg("--plot")
            .arg(out.join("figs"))
            .arg("--animate")
            .arg(out.join("a.gif"))
            .arg("--gltf")
            .arg(out.join("s.glb"))
            .arg("--tree")
            .arg(out.join("t.csv"))
            .arg("--path")
            .arg(out.join("p.csv"))
            .assert()
            .success();
        out
    };
    let (a, b) = (run("a"), run("b"));
    let mut files = vec!["a.gif", "s.glb", "t.csv", "p.csv"]
        .into_iter()
        .map(String::from)
        .collect::<Vec<_>>();
    for name in ["tree_iso", "tree_yz", "path_iso", "path_yz"] {
        files.push(format!("figs/{name}.png"));
        files.push(format!("figs/{name}.svg"));
    }
    for f in files {
        let (x, y) = (std::fs::read(a.join(&f)), std::fs::read(b.join(&f)));
        let (x, y) = (x.expect("written"), y.expect("written"));
        assert!(!x.is_empty() && x == y, "{f} differs between two runs");
    }
}
