//! Colour end to end: sampling textures, vertex colours and materials,
//! painting only visible voxels, bricks that never span two colours, and
//! inventories that limit bricks per colour.

mod common;

use common::*;
use glam::{DVec3, IVec3, UVec3};
use legolizer::brick::{BrickColor, BrickGrid, Layout, TypeCounts, VoxelColors};
use legolizer::config::{Settings, load_inventory};
use legolizer::mesh::{Material, References, Texture, TriangleMesh, load_obj, shapes};
use legolizer::paint::{SurfaceSource, paint_samples, sample_surface, visible_cells};
use legolizer::pipeline::VoxelData;
use legolizer::voxel::{GridSpec, VoxelGrid};
use std::path::{Path, PathBuf};
use std::sync::Arc;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join("legolizer-color").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

const RED: [u8; 3] = [200, 0, 0];
const GREEN: [u8; 3] = [0, 200, 0];
const BLUE: [u8; 3] = [0, 0, 200];
const WHITE: [u8; 3] = [255, 255, 255];

/// A 2 × 2 texture: top left red, top right green, bottom left blue,
/// bottom right white (rows run top down, v up).
fn quadrants() -> Texture {
    Texture {
        width: 2,
        height: 2,
        pixels: vec![RED, GREEN, BLUE, WHITE],
    }
}

/// An 8 × 8 × 8 box whose texture coordinates are (x, z) / 8, so its top
/// face shows the whole texture: u along x, v along z.
fn textured_box() -> TriangleMesh {
    let mut mesh = shapes::cuboid(DVec3::ZERO, DVec3::splat(8.0), false).painted(Material {
        name: "quadrants".into(),
        diffuse: [1.0; 3],
        texture: Some(Arc::new(quadrants())),
    });
    mesh.texcoords = mesh
        .positions
        .iter()
        .map(|p| Some([(p.x / 8.0) as f32, (p.z / 8.0) as f32]))
        .collect();
    mesh
}

#[test]
fn a_texture_with_four_quadrants_paints_the_top_in_four_colours() {
    let mesh = textured_box();
    let spec = GridSpec::unit(UVec3::splat(8));
    let solid = VoxelGrid::from_cells(
        UVec3::splat(8),
        (0..512).map(|i| UVec3::new(i % 8, i / 64, (i / 8) % 8)),
    );
    let visible = visible_cells(&solid);
    assert_eq!(visible.len(), 512 - 6 * 6 * 6, "the box's outer shell");
    let samples = sample_surface(&SurfaceSource::Mesh(mesh), &spec, &visible);
    assert_eq!(samples.len(), visible.len());
    // The top layer's inner voxels: their nearest point is on the top face.
    for s in samples.iter().filter(|s| s.cell.y == 7) {
        let (x, z) = (s.cell.x, s.cell.z);
        if x == 0 || x == 7 || z == 0 || z == 7 {
            continue; // nearer to a side face at the rim
        }
        let expected = match (x < 4, z < 4) {
            (true, true) => BLUE,   // u < ½, v < ½: bottom left
            (false, true) => WHITE, // bottom right
            (true, false) => RED,   // top left
            (false, false) => GREEN,
        };
        assert_eq!(s.rgb, expected, "voxel {}", s.cell);
    }
}

#[test]
fn obj_textures_load_and_a_broken_one_falls_back_to_kd_with_a_warning() {
    let dir = scratch("obj-texture");
    let obj = "mtllib box.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl tex\nf 1/1 2/2 3/3\n";
    std::fs::write(dir.join("box.obj"), obj).unwrap();
    std::fs::write(
        dir.join("box.mtl"),
        "newmtl tex\nKd 0.5 0.25 1\nmap_Kd quad.png\n",
    )
    .unwrap();
    let png = {
        let img = image::RgbImage::from_fn(2, 2, |x, y| {
            image::Rgb(quadrants().pixels[(y * 2 + x) as usize])
        });
        let mut out = std::io::Cursor::new(Vec::new());
        img.write_to(&mut out, image::ImageFormat::Png).unwrap();
        out.into_inner()
    };
    std::fs::write(dir.join("quad.png"), &png).unwrap();
    let mesh = load_obj(&dir.join("box.obj"), None, References::Anywhere).unwrap();
    assert!(mesh.warnings.is_empty(), "{:?}", mesh.warnings);
    let texture = mesh.materials[0].texture.as_ref().expect("decoded");
    assert_eq!((texture.width, texture.height), (2, 2));
    // At corner 0, uv (0, 0): the bottom left texel.
    assert_eq!(mesh.color_at(0, DVec3::X), Some(BLUE));
    // A corrupt texture: the shape and Kd stay, a warning names the file.
    std::fs::write(dir.join("quad.png"), &png[..20]).unwrap();
    let mesh = load_obj(&dir.join("box.obj"), None, References::Anywhere).unwrap();
    assert_eq!(mesh.triangles.len(), 1);
    assert!(mesh.materials[0].texture.is_none());
    assert_eq!(mesh.warnings.len(), 1);
    assert!(mesh.warnings[0].contains("quad.png"), "{:?}", mesh.warnings);
    assert_eq!(mesh.color_at(0, DVec3::X), Some([128, 64, 255]));
}

#[test]
fn an_rle_tga_texture_is_read_by_its_extension() {
    let dir = scratch("tga-texture");
    // Corners with uv (0, 0), (1, 0), (0, 1) and (1, 1).
    let obj = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\nusemtl tex\nf 1/1 2/2 4/4\nf 1/1 4/4 3/3\n";
    std::fs::write(dir.join("m.obj"), obj).unwrap();
    std::fs::write(dir.join("m.mtl"), "newmtl tex\nKd 1 1 1\nmap_Kd quad.tga\n").unwrap();
    // 16 x 16 in four quadrants of one colour each: runs that RLE packs.
    let img = image::RgbImage::from_fn(16, 16, |x, y| {
        image::Rgb(quadrants().pixels[((y / 8) * 2 + x / 8) as usize])
    });
    let mut tga = Vec::new();
    image::codecs::tga::TgaEncoder::new(&mut tga)
        .encode(img.as_raw(), 16, 16, image::ExtendedColorType::Rgb8)
        .unwrap();
    // The image type byte: 10 is run-length encoded true colour.
    assert_eq!(tga[2], 10, "the test writes RLE");
    assert!(tga.len() < 16 * 16 * 3, "RLE packs the runs");
    std::fs::write(dir.join("quad.tga"), &tga).unwrap();
    let mesh = load_obj(&dir.join("m.obj"), None, References::Anywhere).unwrap();
    assert!(mesh.warnings.is_empty(), "{:?}", mesh.warnings);
    let q = quadrants().pixels;
    // Near each corner (barycentric weights of the triangle's corners),
    // the quadrant's colour: uv (0, 0) is the image's bottom left, as
    // OBJ's v runs up. Triangle 0 has uv (0, 0), (1, 0), (1, 1); triangle
    // 1 (0, 0), (1, 1), (0, 1).
    let near = |corner: usize| {
        let mut w = [0.05; 3];
        w[corner] = 0.9;
        DVec3::from_array(w)
    };
    assert_eq!(mesh.color_at(0, near(0)), Some(q[2]), "bottom left");
    assert_eq!(mesh.color_at(0, near(1)), Some(q[3]), "bottom right");
    assert_eq!(mesh.color_at(0, near(2)), Some(q[1]), "top right");
    assert_eq!(mesh.color_at(1, near(2)), Some(q[0]), "top left");
}

#[test]
fn confined_files_a_model_names_stay_in_its_folder() {
    let dir = scratch("confine").join("model");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("../outside.mtl"), "newmtl a\nKd 1 0 0\n").unwrap();
    std::fs::write(
        dir.join("m.obj"),
        "mtllib ../outside.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n",
    )
    .unwrap();
    let open = load_obj(&dir.join("m.obj"), None, References::Anywhere).unwrap();
    assert_eq!(open.color_at(0, DVec3::X), Some([255, 0, 0]));
    assert!(open.warnings.is_empty(), "{:?}", open.warnings);
    let confined = load_obj(&dir.join("m.obj"), None, References::Confined).unwrap();
    assert_eq!(confined.triangles.len(), 1, "the shape stays");
    assert!(
        confined
            .warnings
            .iter()
            .any(|w| w.contains("outside the model's folder")),
        "{:?}",
        confined.warnings
    );
}

#[test]
fn a_broken_mtl_loses_colours_not_the_shape() {
    let dir = scratch("broken-mtl");
    std::fs::write(
        dir.join("m.obj"),
        "mtllib m.mtl\nmtllib /dev/zero\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("m.mtl"),
        "newmtl a\nKd 1\nKs 0.5 0.5\nKd 0.5 0.5\n",
    )
    .unwrap();
    let mesh = load_obj(&dir.join("m.obj"), None, References::Anywhere).unwrap();
    assert_eq!(mesh.triangles.len(), 1);
    assert_eq!(mesh.color_at(0, DVec3::X), Some(WHITE), "`Kd 1` is white");
    assert!(
        mesh.warnings.iter().any(|w| w.contains("/dev/zero")),
        "{:?}",
        mesh.warnings
    );
    assert!(
        mesh.warnings.iter().any(|w| w.contains("m.mtl:4")),
        "{:?}",
        mesh.warnings
    );
}

#[test]
fn vertex_colours_are_read_from_obj() {
    let dir = scratch("vertex-colours");
    std::fs::write(
        dir.join("v.obj"),
        "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n",
    )
    .unwrap();
    let mesh = load_obj(&dir.join("v.obj"), None, References::Anywhere).unwrap();
    assert_eq!(mesh.color_at(0, DVec3::Y), Some([0, 255, 0]));
    assert_eq!(
        mesh.color_at(0, DVec3::new(0.5, 0.0, 0.5)),
        Some([128, 0, 128])
    );
}

/// A 6 × 4 × 6 voxel JSON block, its x < 3 half red and its other half blue.
fn two_colour_block(dir: &Path) -> PathBuf {
    let mut cells = Vec::new();
    let mut colors = Vec::new();
    for y in 0..4 {
        for z in 0..6 {
            for x in 0..6 {
                cells.push(format!("[{x},{y},{z}]"));
                colors.push(if x < 3 { "[200,0,0]" } else { "[0,0,200]" });
            }
        }
    }
    let path = dir.join("two.json");
    std::fs::write(
        &path,
        format!(
            r#"{{"dims": [6, 4, 6], "origin": [0, 0, 0], "voxel_size": [1, 1, 1], "cells": [{}], "colors": [{}]}}"#,
            cells.join(","),
            colors.join(",")
        ),
    )
    .unwrap();
    path
}

/// Every visible voxel's brick has the voxel's colour, and no brick spans
/// two colours.
fn assert_colours_kept(layout: &Layout, colors: &VoxelColors) {
    let index = layout.index();
    for (cell, code) in colors.iter() {
        if let Some(b) = index.brick_at(cell).map(|(_, b)| b) {
            assert_eq!(b.color, BrickColor::Ldraw(code), "the brick at {cell}");
        }
    }
    for b in &layout.bricks {
        assert_eq!(
            colors.merged(b.cells()),
            Some(b.color),
            "{b:?} spans colours"
        );
    }
}

#[test]
fn a_two_colour_block_keeps_its_colours_and_its_inside_merges_with_either() {
    let dir = scratch("two-colour");
    let input = two_colour_block(&dir);
    let mut s = settings(32, 1, &[]);
    s.config.preprocess.shell = legolizer::config::ShellThickness::uniform(2);
    let library = s.library.clone();
    let mut app = run(input, s);
    let colors = app.world().resource::<VoxelColors>().clone();
    // Only the outside is painted: 6³-ish shell of a 6 × 4 × 6 block.
    assert_eq!(colors.len(), 6 * 4 * 6 - 4 * 2 * 4);
    let voxels = target_voxels(app.world());
    let layout = layout(&mut app);
    assert_exact_cover(&layout, &voxels, &library);
    assert_colours_kept(&layout, &colors);
    // The hidden voxels are the wildcard: free to join either colour.
    let hidden: Vec<IVec3> = voxels
        .iter()
        .copied()
        .filter(|&c| colors.color_at(c) == BrickColor::Wildcard)
        .collect();
    assert_eq!(hidden.len(), 4 * 2 * 4);
    let index = layout.index();
    let mixed = hidden.iter().any(|&c| {
        let b = index.brick_at(c).unwrap().1;
        b.color != BrickColor::Wildcard
    });
    let counts: Vec<usize> = [
        BrickColor::Ldraw(4),
        BrickColor::Ldraw(1),
        BrickColor::Wildcard,
    ]
    .iter()
    .map(|c| layout.bricks.iter().filter(|b| b.color == *c).count())
    .collect();
    eprintln!("bricks red, blue, hidden: {counts:?}; a hidden voxel in a coloured brick: {mixed}");
}

#[test]
fn coloured_samples_keep_every_visible_colour_through_refine_and_connect() {
    for (model, resolution) in [
        ("figure.obj", 24),
        ("toadstool.vox", 16),
        ("color-cube.obj", 16),
    ] {
        let s = settings(resolution, 3, &[]);
        let mut app = run(asset(model), s);
        let colors = app.world().resource::<VoxelColors>().clone();
        assert!(colors.len() > 50, "{model}: {} painted", colors.len());
        let layout = layout(&mut app);
        assert_colours_kept(&layout, &colors);
        let distinct: std::collections::HashSet<u16> = colors.iter().map(|(_, c)| c).collect();
        assert!(distinct.len() >= 3, "{model}: {distinct:?}");
    }
}

#[test]
fn per_colour_quantity_fitting_is_exact() {
    // A red 1x4 on a red 1x4; the user owns one red 1x4 and red 1x2s, and
    // blue 1x4s that cannot stand in for red.
    let dir = scratch("per-colour");
    let inv = dir.join("owned.ron");
    std::fs::write(
        &inv,
        r#"(name: "t", bricks: [
            (part: "3010", color: 4, quantity: 1),
            (part: "3004", color: 4, quantity: 10),
            (part: "3010", color: 1, quantity: 5),
            (part: "3005", quantity: 10),
        ])"#,
    )
    .unwrap();
    let mut settings = Settings::embedded_default();
    settings.use_inventory(&inv).unwrap();
    let lib = settings.library.clone();
    let red = |x: i32, y: i32, dims: [u32; 3]| legolizer::brick::Brick {
        color: BrickColor::Ldraw(4),
        ..legolizer::brick::Brick::wildcard([x, y, 0], dims)
    };
    let mut index = Layout {
        dims: UVec3::new(4, 2, 1),
        bricks: vec![red(0, 0, [4, 1, 1]), red(0, 1, [4, 1, 1])],
    }
    .index();
    assert_eq!(TypeCounts::of(&index, &lib).excess(), 1);
    let fit = legolizer::refine::fit_quantities(&mut index, &lib);
    assert!(fit.shortfalls.is_empty(), "{:?}", fit.shortfalls);
    let layout = index.layout();
    let fours = layout.bricks.iter().filter(|b| b.dims.x == 4).count();
    let twos = layout.bricks.iter().filter(|b| b.dims.x == 2).count();
    assert_eq!((fours, twos), (1, 2));
    assert!(
        layout
            .bricks
            .iter()
            .all(|b| b.color == BrickColor::Ldraw(4))
    );
    // Without red 1x2s the shortfall names the part and the colour.
    std::fs::write(&inv, r#"(name: "t", bricks: [(part: "3010", color: 4, quantity: 1), (part: "3010", color: 1, quantity: 5)])"#).unwrap();
    let mut settings = Settings::embedded_default();
    settings.use_inventory(&inv).unwrap();
    let counts = TypeCounts::of(&layout.index(), &settings.library);
    let short = counts.shortfalls();
    assert_eq!(short.len(), 1, "{short:?}");
    assert_eq!(
        (short[0].label.as_str(), short[0].color, short[0].missing),
        ("1x2", Some(4), 2)
    );
}

#[test]
fn rebrickable_and_bricklink_inventories_are_read() {
    let dir = scratch("inventories");
    let s = Settings::embedded_default();
    let csv = dir.join("parts.csv");
    // Rebrickable colour ids: 4 red, 1050 coral; 3023 is a plate, skipped.
    std::fs::write(&csv, "Part,Color,Quantity,Is Spare\n3001,4,12,False\n3001,1050,3,False\n3023,4,8,False\n3001,4,2,True\n").unwrap();
    let (stock, warnings) = load_inventory(&csv, &s.library, &s.full_palette).unwrap();
    let lib = s.library.clone().with_stock(stock);
    let two_by_four = lib.by_part("3001").unwrap();
    assert_eq!(lib.owned_total(two_by_four), Some(17));
    assert!(warnings.iter().any(|w| w.contains("3023")), "{warnings:?}");
    let xml = dir.join("wanted.xml");
    std::fs::write(
        &xml,
        "<INVENTORY>\n<ITEM><ITEMTYPE>P</ITEMTYPE><ITEMID>3004</ITEMID><COLOR>5</COLOR><MINQTY>7</MINQTY></ITEM>\n<ITEM><ITEMTYPE>S</ITEMTYPE><ITEMID>5623-1</ITEMID><MINQTY>1</MINQTY></ITEM>\n<ITEM><ITEMTYPE>P</ITEMTYPE><ITEMID>3005</ITEMID><QTY>4</QTY></ITEM>\n</INVENTORY>\n",
    )
    .unwrap();
    let (stock, _) = load_inventory(&xml, &s.library, &s.full_palette).unwrap();
    let legolizer::config::Stock::Owned { items, .. } = stock else {
        panic!("an inventory");
    };
    let brief: Vec<(String, Option<u16>, u32)> = items
        .iter()
        .map(|o| (s.library.get(o.ty).part.clone(), o.color, o.quantity))
        .collect();
    assert_eq!(
        brief,
        [
            ("3004".to_string(), Some(4), 7),
            ("3005".to_string(), None, 4)
        ]
    );
}

#[test]
fn broken_inventories_get_positioned_errors() {
    let dir = scratch("broken-inventories");
    let s = Settings::embedded_default();
    let check = |name: &str, text: &str, at: (usize, usize), says: &str| {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        let e = load_inventory(&path, &s.library, &s.full_palette).unwrap_err();
        assert_eq!((e.line, e.col), at, "{name}: {e}");
        assert!(e.to_string().contains(says), "{name}: {e}");
        assert!(e.to_string().contains(name), "{name}: {e}");
    };
    check(
        "neg.csv",
        "Part,Color,Quantity\n3001,4,-3\n",
        (2, 8),
        "quantity -3 is negative",
    );
    check(
        "colour.csv",
        "Part,Color,Quantity\n3001,999,3\n",
        (2, 6),
        "Rebrickable colour 999",
    );
    check(
        "header.csv",
        "Item,Qty\n3001,3\n",
        (1, 1),
        "no `part` column",
    );
    check(
        "colour.xml",
        "<INVENTORY>\n  <ITEM><ITEMID>3001</ITEMID><COLOR>9999</COLOR><MINQTY>1</MINQTY></ITEM>\n</INVENTORY>",
        (2, 30),
        "BrickLink colour 9999",
    );
    check("bad.xml", "<INVENTORY><ITEM>", (1, 1), "not valid XML");
    check(
        "part.ron",
        "(name: \"x\", bricks: [\n  (part: \"3005\", quantity: 1),\n  (part: \"99999\", quantity: 1),\n])",
        (3, 4),
        "part 99999 is not a brick",
    );
    check(
        "colour.ron",
        "(name: \"x\", bricks: [(part: \"3005\", color: 9999, quantity: 1)])",
        (1, 23),
        "LDraw colour 9999",
    );
    check(
        "neg.ron",
        "(name: \"x\", bricks: [(part: \"3005\", quantity: -1)])",
        (1, 37),
        "quantity -1 is negative",
    );
}

#[test]
fn an_uncoloured_model_paints_nothing() {
    let mut app = run(asset("heart.obj"), settings(16, 1, &[]));
    assert!(app.world().resource::<VoxelColors>().is_empty());
    let layout = layout(&mut app);
    assert!(
        layout
            .bricks
            .iter()
            .all(|b| b.color == BrickColor::Wildcard)
    );
    let data = app.world().resource::<VoxelData>();
    assert!(data.preprocessed.is_some());
}

#[test]
fn one_colour_paints_every_visible_voxel() {
    let mut s = settings(16, 1, &[]);
    s.config.color.single = Some(4);
    let mut app = run(asset("heart.obj"), s);
    let colors = app.world().resource::<VoxelColors>().clone();
    assert!(!colors.is_empty());
    assert!(colors.iter().all(|(_, c)| c == 4));
    let layout = layout(&mut app);
    let index = layout.index();
    let visible = colors
        .iter()
        .filter(|(c, _)| index.key_at(*c).is_some())
        .count();
    assert_eq!(visible, colors.len());
    let _ = IVec3::ZERO;
}

/// The LDraw colour table's value (`0 !COLOUR … CODE c VALUE #RRGGBB`) of
/// every colour of `config/colors/lego-solid.ron`, from LDraw.org's
/// `LDConfig.ldr` as it stands since its colours were revised to LEGO's
/// own values (the revision that made Reddish Brown #5F3109 and Yellow
/// #FAC80A). The table before it had Light Bluish Gray #A0A5A9, Dark
/// Bluish Gray #6C6E68, Medium Blue #5A93DB, Light Nougat #F6D7B3 and
/// Nougat #D09168; tools still shipping that older file show those.
const LDCONFIG: [(u16, u32); 42] = [
    (0, 0x1B2A34),
    (1, 0x1E5AA8),
    (2, 0x00852B),
    (3, 0x069D9F),
    (4, 0xB40000),
    (5, 0xD3359D),
    (10, 0x58AB41),
    (14, 0xFAC80A),
    (15, 0xF4F4F4),
    (19, 0xD7BA8C),
    (22, 0x671F81),
    (25, 0xD67923),
    (26, 0x901F76),
    (27, 0xA5CA18),
    (28, 0x897D62),
    (29, 0xFF9ECD),
    (30, 0xA06EB9),
    (31, 0xCDA4DE),
    (70, 0x5F3109),
    (71, 0x969696),
    (72, 0x646464),
    (73, 0x7396C8),
    (78, 0xFFC995),
    (84, 0xAA7D55),
    (85, 0x441A91),
    (92, 0xBB805A),
    (191, 0xFCAC00),
    (212, 0x9DC3F7),
    (226, 0xFFEC6C),
    (272, 0x19325A),
    (288, 0x00451A),
    (308, 0x352100),
    (320, 0x720012),
    (321, 0x469BC3),
    (322, 0x68C3E2),
    (323, 0xD3F2EA),
    (326, 0xE2F99A),
    (330, 0x77774E),
    (353, 0xFF6D77),
    (378, 0x708E7C),
    (379, 0x70819A),
    (484, 0x91501C),
];

#[test]
fn every_palette_colour_is_the_ldraw_tables() {
    let s: Settings = settings(16, 1, &[]);
    let palette = &s.full_palette;
    assert_eq!(palette.colors.len(), LDCONFIG.len(), "one value per colour");
    for (code, value) in LDCONFIG {
        let c = palette
            .get(code)
            .unwrap_or_else(|| panic!("colour {code} is in the palette"));
        let [r, g, b] = c.rgb;
        assert_eq!(
            (u32::from(r) << 16) | (u32::from(g) << 8) | u32::from(b),
            value,
            "{} ({code}): #{r:02X}{g:02X}{b:02X}, the table's #{value:06X}",
            c.name
        );
    }
}

#[test]
fn a_head_textured_in_dark_skin_tones_is_painted_in_browns_and_tans_not_greys() {
    // Four skin tones from dark brown to tan, one a quadrant, on the box
    // whose top shows the whole texture and whose sides its edges.
    let tones = [
        [0x5A, 0x38, 0x25],
        [0x7A, 0x4E, 0x33],
        [0xA0, 0x69, 0x4A],
        [0xC5, 0x8C, 0x68],
    ];
    let mut mesh = textured_box();
    mesh.materials[0].texture = Some(Arc::new(Texture {
        width: 2,
        height: 2,
        pixels: tones.to_vec(),
    }));
    let spec = GridSpec::unit(UVec3::splat(8));
    let solid = VoxelGrid::from_cells(
        UVec3::splat(8),
        (0..512).map(|i| UVec3::new(i % 8, i / 64, (i / 8) % 8)),
    );
    let samples = sample_surface(&SurfaceSource::Mesh(mesh), &spec, &visible_cells(&solid));
    let s = settings(16, 1, &[]);
    let (colors, _) = paint_samples(&samples, &s);
    assert_eq!(
        colors.len(),
        samples.len(),
        "every visible voxel is painted"
    );
    // Reddish Brown, Dark Brown, Medium Nougat, Nougat, Dark Tan, Tan,
    // Light Nougat and Dark Orange (the browns and tans of the palette).
    const BROWNS: [u16; 8] = [70, 308, 84, 92, 28, 19, 78, 484];
    let mut used: Vec<u16> = colors.iter().map(|(_, c)| c).collect();
    used.sort_unstable();
    used.dedup();
    let names: Vec<&str> = used.iter().map(|&c| s.full_palette.name_of(c)).collect();
    assert!(used.iter().all(|c| BROWNS.contains(c)), "{names:?}");
    // The four tones are told apart: at least three colours.
    assert!(used.len() >= 3, "{names:?}");
}
