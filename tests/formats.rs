//! The mesh formats people have: the same closed mesh as OBJ, STL (binary
//! and ASCII), PLY (ASCII and binary) and glTF (.gltf and .glb) gives the
//! same voxels; colours come through; `--up auto` takes each format's own
//! convention; MagicaVoxel scenes place every model; bad files are errors
//! that name the file and the place. Every fixture is written here.

mod common;

use common::mesh_files::ell;
use common::*;
use glam::DVec3;
use legolizer::config::UpAxis;
use legolizer::mesh::{ascii_ply, ascii_stl, binary_ply, binary_stl, glb, gltf_buffer, gltf_json};
use legolizer::mesh::{shapes, to_obj};
use legolizer::pipeline::VoxelData;
use legolizer::voxel::VoxelGrid;
use std::path::{Path, PathBuf};
use std::process::Command;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join("legolizer-formats").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn solid_of(path: &Path, up: UpAxis) -> VoxelGrid {
    let mut s = settings(16, 1, &[]);
    s.config.grid.up = up;
    let app = run(path.to_path_buf(), s);
    app.world()
        .resource::<VoxelData>()
        .voxelized
        .as_ref()
        .unwrap()
        .solid
        .clone()
}

#[test]
fn the_same_mesh_in_every_format_gives_the_same_voxels() {
    let dir = scratch("same");
    let m = ell(false);
    std::fs::write(dir.join("ell.obj"), to_obj(&m, "ell")).unwrap();
    std::fs::write(dir.join("ell-binary.stl"), binary_stl(&m)).unwrap();
    std::fs::write(dir.join("ell-ascii.stl"), ascii_stl(&m)).unwrap();
    std::fs::write(dir.join("ell-ascii.ply"), ascii_ply(&m, None)).unwrap();
    std::fs::write(dir.join("ell-binary.ply"), binary_ply(&m)).unwrap();
    std::fs::write(dir.join("ell.bin"), gltf_buffer(&m)).unwrap();
    std::fs::write(
        dir.join("ell.gltf"),
        gltf_json(&m, Some("ell.bin"), [1.0; 4], None),
    )
    .unwrap();
    std::fs::write(dir.join("ell.glb"), glb(&m)).unwrap();
    let reference = solid_of(&dir.join("ell.obj"), UpAxis::Y);
    assert!(reference.count() > 50);
    for file in [
        "ell-binary.stl",
        "ell-ascii.stl",
        "ell-ascii.ply",
        "ell-binary.ply",
        "ell.gltf",
        "ell.glb",
    ] {
        assert_eq!(solid_of(&dir.join(file), UpAxis::Y), reference, "{file}");
    }
}

#[test]
fn up_auto_stands_a_z_up_stl_and_a_y_up_gltf_the_same_way() {
    let dir = scratch("auto");
    let y_up = ell(false);
    std::fs::write(dir.join("ell.bin"), gltf_buffer(&y_up)).unwrap();
    std::fs::write(
        dir.join("ell.gltf"),
        gltf_json(&y_up, Some("ell.bin"), [1.0; 4], None),
    )
    .unwrap();
    std::fs::write(dir.join("ell.stl"), binary_stl(&ell(true))).unwrap();
    let a = solid_of(&dir.join("ell.gltf"), UpAxis::Auto);
    let b = solid_of(&dir.join("ell.stl"), UpAxis::Auto);
    assert_eq!(a, b);
    // Read as Y up, the STL lies on its side.
    assert_ne!(solid_of(&dir.join("ell.stl"), UpAxis::Y), a);
}

#[test]
fn ply_vertex_colours_and_gltf_base_colour_paint_the_sculpture() {
    let dir = scratch("colours");
    let m = shapes::cuboid(DVec3::ZERO, DVec3::splat(6.0), false);
    std::fs::write(dir.join("box.ply"), ascii_ply(&m, Some([0, 133, 43]))).unwrap();
    std::fs::write(dir.join("box.bin"), gltf_buffer(&m)).unwrap();
    // Linear (0.5, 0.0, 0.0, 1): sRGB (188, 0, 0), nearest LEGO Red.
    std::fs::write(
        dir.join("box.gltf"),
        gltf_json(&m, Some("box.bin"), [0.5, 0.0, 0.0, 1.0], None),
    )
    .unwrap();
    for (file, code) in [("box.ply", 2u16), ("box.gltf", 4)] {
        let app = run(dir.join(file), settings(8, 1, &[]));
        let colors = app.world().resource::<legolizer::brick::VoxelColors>();
        assert!(!colors.is_empty(), "{file}");
        assert!(
            colors.iter().all(|(_, c)| c == code),
            "{file}: {:?}",
            colors.iter().next()
        );
    }
}

fn vox_with_scene(second_at: &str, shape_model: u32, cycle: bool) -> Vec<u8> {
    use dot_vox::{DotVoxData, Frame, Model, SceneNode, ShapeModel, Size, Voxel};
    let cube = |i: u8| Model {
        size: Size { x: 2, y: 2, z: 2 },
        voxels: (0..8)
            .map(|k| Voxel {
                x: k & 1,
                y: (k >> 1) & 1,
                z: k >> 2,
                i,
            })
            .collect(),
    };
    let frame = |t: &str| {
        let mut a = dot_vox::Dict::default();
        if !t.is_empty() {
            a.insert("_t".to_string(), t.to_string());
        }
        Frame::new(a)
    };
    let node = |child, t: &str| SceneNode::Transform {
        attributes: Default::default(),
        frames: vec![frame(t)],
        child,
        layer_id: 0,
    };
    let shape = |model_id| SceneNode::Shape {
        attributes: Default::default(),
        models: vec![ShapeModel {
            model_id,
            attributes: Default::default(),
        }],
    };
    let scenes = vec![
        node(1, ""),
        SceneNode::Group {
            attributes: Default::default(),
            children: vec![2, 4],
        },
        node(3, ""),
        shape(0),
        node(if cycle { 0 } else { 5 }, second_at),
        shape(shape_model),
    ];
    let data = DotVoxData {
        version: 150,
        index_map: Vec::new(),
        models: vec![cube(10), cube(20)],
        palette: dot_vox::DEFAULT_PALETTE.to_vec(),
        materials: Vec::new(),
        scenes,
        layers: Vec::new(),
    };
    let mut out = Vec::new();
    data.write_vox(&mut out).unwrap();
    out
}

#[test]
fn a_vox_scene_places_every_model_where_its_transform_says() {
    let dir = scratch("vox-scene");
    let path = dir.join("two.vox");
    std::fs::write(&path, vox_with_scene("6 0 0", 1, false)).unwrap();
    let app = run(path, settings(16, 1, &[]));
    let solid = &app
        .world()
        .resource::<VoxelData>()
        .voxelized
        .as_ref()
        .unwrap()
        .solid;
    // Two 2³ cubes 6 apart along x: 16 voxels in an 8 × 2 × 2 grid, a gap
    // of 4 between them.
    assert_eq!(solid.dims(), glam::UVec3::new(8, 2, 2));
    assert_eq!(solid.count(), 16);
    assert!(solid.get(glam::UVec3::new(0, 0, 0)) && solid.get(glam::UVec3::new(7, 1, 1)));
    assert!(!solid.get(glam::UVec3::new(3, 0, 0)));
}

fn build_error(path: &Path) -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_legolizer"))
        .args([
            "build",
            path.to_str().unwrap(),
            "-o",
            path.with_extension("ldr").to_str().unwrap(),
        ])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert_eq!(o.status.code(), Some(1), "{}: {err}", path.display());
    assert!(err.contains(path.to_str().unwrap()), "{err}");
    assert!(err.contains("fix:"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    err
}

#[test]
fn broken_files_are_errors_that_name_the_file_and_the_place() {
    let dir = scratch("broken");
    let m = ell(false);
    let mut stl = binary_stl(&m);
    stl.truncate(stl.len() - 30);
    std::fs::write(dir.join("short.stl"), &stl).unwrap();
    assert!(build_error(&dir.join("short.stl")).contains("truncated"));
    // A PLY header that counts 1,000 vertices for the 3 it has.
    let ply = ascii_ply(&m, None).replacen(
        &format!("element vertex {}", m.positions.len()),
        "element vertex 100000",
        1,
    );
    std::fs::write(dir.join("lies.ply"), ply).unwrap();
    build_error(&dir.join("lies.ply"));
    // glTF: a missing buffer file, an accessor past its buffer, an index out of range.
    std::fs::write(
        dir.join("nobuf.gltf"),
        gltf_json(&m, Some("missing.bin"), [1.0; 4], None),
    )
    .unwrap();
    assert!(build_error(&dir.join("nobuf.gltf")).contains("buffer"));
    std::fs::write(dir.join("ell.bin"), gltf_buffer(&m)).unwrap();
    std::fs::write(
        dir.join("accessor.gltf"),
        gltf_json(&m, Some("ell.bin"), [1.0; 4], Some(100_000)),
    )
    .unwrap();
    build_error(&dir.join("accessor.gltf"));
    let mut bad_index = m.clone();
    bad_index.triangles[0][0] = 9999;
    std::fs::write(dir.join("index.bin"), gltf_buffer(&bad_index)).unwrap();
    std::fs::write(
        dir.join("index.gltf"),
        gltf_json(&m, Some("index.bin"), [1.0; 4], None),
    )
    .unwrap();
    assert!(build_error(&dir.join("index.gltf")).contains("out of range"));
    // .vox: a scene graph cycle, a model id out of range.
    std::fs::write(dir.join("cycle.vox"), vox_with_scene("6 0 0", 1, true)).unwrap();
    assert!(build_error(&dir.join("cycle.vox")).contains("cycle"));
    std::fs::write(dir.join("model.vox"), vox_with_scene("6 0 0", 7, false)).unwrap();
    assert!(build_error(&dir.join("model.vox")).contains("model 7"));
    // An unknown extension lists the supported ones.
    std::fs::write(dir.join("thing.3ds"), b"nothing").unwrap();
    let err = build_error(&dir.join("thing.3ds"));
    assert!(
        err.contains(".stl") && err.contains(".gltf") && err.contains(".vox"),
        "{err}"
    );
}

#[test]
fn object_picks_one_named_part() {
    let dir = scratch("object");
    let mut obj = to_obj(
        &shapes::cuboid(DVec3::ZERO, DVec3::splat(2.0), false),
        "two boxes",
    );
    obj = obj.replacen("v ", "o first\nv ", 1);
    let second = to_obj(
        &shapes::cuboid(DVec3::splat(3.0), DVec3::splat(5.0), false),
        "",
    );
    let shifted: String = second
        .lines()
        .map(|l| match l.strip_prefix("f ") {
            Some(f) => format!(
                "f {}\n",
                f.split(' ')
                    .map(|i| (i.parse::<u32>().unwrap() + 8).to_string())
                    .collect::<Vec<_>>()
                    .join(" ")
            ),
            None if l.starts_with("v ") => format!("{l}\n"),
            None => String::new(),
        })
        .collect();
    obj.push_str("o second\n");
    obj.push_str(&shifted);
    std::fs::write(dir.join("two.obj"), obj).unwrap();
    let count = |object: Option<&str>| {
        let mut s = settings(10, 1, &[]);
        s.object = object.map(str::to_string);
        let app = run(dir.join("two.obj"), s);
        app.world().resource::<VoxelData>().stats.triangles
    };
    assert_eq!(count(None), 24);
    assert_eq!(count(Some("second")), 12);
    let o = Command::new(env!("CARGO_BIN_EXE_legolizer"))
        .args([
            "build",
            dir.join("two.obj").to_str().unwrap(),
            "-o",
            dir.join("x.ldr").to_str().unwrap(),
            "--object",
            "third",
        ])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        err.contains("no object is named `third`") && err.contains("first, second"),
        "{err}"
    );
}
