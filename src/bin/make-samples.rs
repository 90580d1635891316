//! Generates the sample models in `assets/models/`: every model the project
//! ships is made here, so none is third-party.
//!
//! `cargo run --bin make-samples [OUT_DIR]` (default `assets/models`).

use glam::{DVec3, UVec3};
use legolizer::atomic_write::write_atomic;
use legolizer::mesh::{Material, Texture, TriangleMesh, shapes, to_obj, to_obj_with_materials};
use legolizer::voxel::io::{self, VoxelFormat, VoxelModel};
use legolizer::voxel::{GridSpec, VoxelGrid};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;

/// The boxes of a stick figure, touching (not overlapping) so ray parity
/// stays exact; its limbs are thin enough that low resolutions break them.
/// Each with its name and colour: a yellow skin, a red shirt, blue trousers.
fn figure_parts() -> [(TriangleMesh, &'static str, [f32; 3]); 7] {
    let b = |lo: [f64; 3], hi: [f64; 3]| {
        shapes::cuboid(DVec3::from_array(lo), DVec3::from_array(hi), false)
    };
    let (skin, shirt, trousers) = ([0.98, 0.78, 0.04], [0.71, 0.0, 0.0], [0.12, 0.35, 0.66]);
    [
        (b([-0.5, 5.0, -0.5], [0.5, 6.0, 0.5]), "head", skin),
        (b([-0.15, 4.7, -0.15], [0.15, 5.0, 0.15]), "neck", skin),
        (b([-0.8, 2.6, -0.35], [0.8, 4.7, 0.35]), "shirt", shirt),
        (b([-2.4, 4.3, -0.15], [-0.8, 4.6, 0.15]), "left-arm", skin),
        (b([0.8, 4.3, -0.15], [2.4, 4.6, 0.15]), "right-arm", skin),
        (b([-0.7, 0.0, -0.2], [-0.3, 2.6, 0.2]), "left-leg", trousers),
        (b([0.3, 0.0, -0.2], [0.7, 2.6, 0.2]), "right-leg", trousers),
    ]
}

/// The stick figure, each part without (`false`) or with its MTL material.
fn stick_figure(painted: bool) -> TriangleMesh {
    let mut mesh = TriangleMesh::default();
    for (part, name, rgb) in figure_parts() {
        let part = if painted {
            part.painted(material(name, rgb, None))
        } else {
            part
        };
        mesh.append(&part);
    }
    mesh
}

fn material(name: &str, diffuse: [f32; 3], texture: Option<Arc<Texture>>) -> Material {
    Material {
        name: name.to_string(),
        diffuse,
        texture,
    }
}

/// The 3 × 2 atlas of `color_cube`: six colours, each tile framed in white.
fn cube_atlas() -> Texture {
    let tiles: [[u8; 3]; 6] = [
        [180, 0, 0],
        [0, 133, 43],
        [30, 90, 168],
        [250, 200, 10],
        [214, 121, 35],
        [103, 31, 129],
    ];
    let (tile, width, height) = (64u32, 192u32, 128u32);
    let mut pixels = Vec::with_capacity((width * height) as usize);
    for y in 0..height {
        for x in 0..width {
            // Image rows run top down; the atlas's bottom row (v < ½) is the
            // image's lower half.
            let (tx, ty) = (x / tile, 1 - y / tile);
            let (lx, ly) = (x % tile, y % tile);
            let frame = lx < 8 || ly < 8 || lx >= tile - 8 || ly >= tile - 8;
            pixels.push(if frame {
                [244, 244, 244]
            } else {
                tiles[(ty * 3 + tx) as usize]
            });
        }
    }
    Texture {
        width,
        height,
        pixels,
    }
}

/// The texture as a file of `format` (PNG, or TGA, which `image` writes
/// run-length encoded).
fn image_bytes(t: &Texture, format: image::ImageFormat) -> Result<Vec<u8>, String> {
    let flat: Vec<u8> = t.pixels.iter().flatten().copied().collect();
    let image = image::RgbImage::from_raw(t.width, t.height, flat).ok_or("texture size")?;
    let mut out = std::io::Cursor::new(Vec::new());
    image
        .write_to(&mut out, format)
        .map_err(|e| e.to_string())?;
    Ok(out.into_inner())
}

/// A head: a sphere whose texture (wrapped around it, v from the bottom)
/// is dark brown skin with a lighter band at the cheeks and dark hair on
/// top, as textured heads of OBJ model sets often are; its texture is an
/// RLE TGA, as theirs often is.
fn head() -> TriangleMesh {
    const SKIN: [u8; 3] = [0x7A, 0x4E, 0x33];
    const CHEEKS: [u8; 3] = [0xA0, 0x69, 0x4A];
    const HAIR: [u8; 3] = [0x3B, 0x22, 0x19];
    let (width, height) = (64u32, 32u32);
    let pixels = (0..width * height)
        .map(|i| match i / width {
            // Rows from the image's top, which is v = 1: the hair.
            0..=9 => HAIR,
            16..=19 => CHEEKS,
            _ => SKIN,
        })
        .collect();
    let texture = Arc::new(Texture {
        width,
        height,
        pixels,
    });
    let (centre, radius) = (DVec3::ZERO, 1.0);
    let mut mesh =
        shapes::sphere(centre, radius, 48).painted(material("head", [1.0; 3], Some(texture)));
    mesh.texcoords = mesh
        .positions
        .iter()
        .map(|p| {
            let d = (*p - centre) / radius;
            let u = d.z.atan2(d.x) / std::f64::consts::TAU + 0.5;
            Some([u as f32, ((d.y + 1.0) / 2.0) as f32])
        })
        .collect();
    mesh
}

/// A sphere whose vertex colours run through the hues from bottom to top.
fn rainbow_sphere() -> TriangleMesh {
    let mut mesh = shapes::sphere(DVec3::ZERO, 1.0, 48);
    mesh.vertex_colors = mesh
        .positions
        .iter()
        .map(|p| {
            let h = ((p.y + 1.0) / 2.0 * 5.0) as f32; // red .. magenta
            let (i, f) = (h.floor() as i32, h.fract());
            let (q, t) = (1.0 - f, f);
            Some(match i {
                0 => [1.0, t, 0.0],
                1 => [q, 1.0, 0.0],
                2 => [0.0, 1.0, t],
                3 => [0.0, q, 1.0],
                4 => [t, 0.0, 1.0],
                _ => [1.0, 0.0, 1.0],
            })
        })
        .collect();
    mesh
}

/// A toadstool as a coloured voxel model: a red cap with white spots on a
/// cream stem.
fn toadstool() -> VoxelModel {
    let dims = UVec3::new(12, 11, 12);
    let mut grid = VoxelGrid::new(dims);
    let mut colors = bevy::platform::collections::HashMap::new();
    let centre = 5.5f32;
    for y in 0..dims.y {
        for z in 0..dims.z {
            for x in 0..dims.x {
                let (dx, dz) = (x as f32 - centre, z as f32 - centre);
                let r = (dx * dx + dz * dz).sqrt();
                let color = if y < 6 {
                    (r < 2.3).then_some([228, 205, 158])
                } else {
                    // A dome: radius 6 at its rim, shrinking toward the top.
                    let rim = 6.0 * (1.0 - ((y - 6) as f32 / 5.0).powi(2)).sqrt();
                    (r < rim.max(1.0)).then(|| {
                        let spot = (x + 2 * z + 3 * y) % 7 == 0;
                        if spot { [244, 244, 244] } else { [200, 20, 20] }
                    })
                };
                if let Some(rgb) = color {
                    let c = UVec3::new(x, y, z);
                    grid.set(c, true);
                    colors.insert(c, rgb);
                }
            }
        }
    }
    VoxelModel {
        spec: GridSpec::unit(dims),
        grid,
        colors,
    }
}

fn block(w: u32, h: u32, d: u32) -> VoxelModel {
    let dims = UVec3::new(w, h, d);
    let cells = (0..w * h * d).map(|i| UVec3::new(i % w, i / (w * d), (i / w) % d));
    VoxelModel::uncolored(GridSpec::unit(dims), VoxelGrid::from_cells(dims, cells))
}

fn write(path: &Path, bytes: &[u8]) -> Result<(), String> {
    write_atomic(path, bytes).map_err(|e| e.to_string())?;
    println!("wrote {}", path.display());
    Ok(())
}

fn run(dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let note = "Generated by `cargo run --bin make-samples` (Legolizer).";
    let meshes = [
        ("heart.obj", shapes::heart(2.0, 48), "A heart, point down."),
        (
            "sphere.obj",
            shapes::sphere(DVec3::ZERO, 1.0, 48),
            "A unit sphere.",
        ),
        (
            "stick-figure.obj",
            stick_figure(false),
            "A stick figure with thin limbs.",
        ),
    ];
    for (name, mesh, what) in meshes {
        write(
            &dir.join(name),
            to_obj(&mesh, &format!("{what}\n{note}")).as_bytes(),
        )?;
    }
    for (w, h, d) in [(6, 2, 6), (6, 3, 6)] {
        let path = dir.join(format!("block-{w}x{h}x{d}.vox"));
        let bytes = io::encode(&block(w, h, d), VoxelFormat::MagicaVoxel, &path)
            .map_err(|e| e.to_string())?;
        write(&path, &bytes)?;
    }
    // Coloured samples: materials, a texture, vertex colours, a .vox palette.
    let atlas = Arc::new(cube_atlas());
    let cube = shapes::textured_cuboid(DVec3::splat(-1.0), DVec3::splat(1.0)).painted(material(
        "color-cube",
        [1.0; 3],
        Some(atlas.clone()),
    ));
    let painted = [
        (
            "heart-red",
            shapes::heart(2.0, 48).painted(material("red", [0.71, 0.0, 0.0], None)),
            "A heart, point down, in red (an MTL material).",
            image::ImageFormat::Png,
        ),
        (
            "figure",
            stick_figure(true),
            "A stick figure in three colours (MTL materials).",
            image::ImageFormat::Png,
        ),
        (
            "color-cube",
            cube,
            "A cube textured from a 3 x 2 atlas: a colour per face.",
            image::ImageFormat::Png,
        ),
        (
            "rainbow-sphere",
            rainbow_sphere(),
            "A sphere with vertex colours, red at the bottom to magenta at the top.",
            image::ImageFormat::Png,
        ),
        (
            "head",
            head(),
            "A head textured in dark brown skin tones with dark hair, from an RLE TGA.",
            image::ImageFormat::Tga,
        ),
    ];
    for (stem, mesh, what, format) in painted {
        let ext = format.extensions_str()[0];
        let files = to_obj_with_materials(
            &mesh,
            &format!("{what}\n{note}"),
            &format!("{stem}.mtl"),
            ext,
        );
        write(&dir.join(format!("{stem}.obj")), files.obj.as_bytes())?;
        if let Some(mtl) = files.mtl {
            write(&dir.join(format!("{stem}.mtl")), mtl.as_bytes())?;
        }
        for m in &mesh.materials {
            if let Some(t) = &m.texture {
                write(
                    &dir.join(format!("{}.{ext}", m.name)),
                    &image_bytes(t, format)?,
                )?;
            }
        }
    }
    let path = dir.join("toadstool.vox");
    let bytes =
        io::encode(&toadstool(), VoxelFormat::MagicaVoxel, &path).map_err(|e| e.to_string())?;
    write(&path, &bytes)?;
    Ok(())
}

fn main() -> ExitCode {
    let dir = std::env::args()
        .nth(1)
        .map_or_else(|| PathBuf::from("assets/models"), PathBuf::from);
    match run(&dir) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
