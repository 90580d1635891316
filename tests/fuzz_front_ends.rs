//! A bounded, reproducible fuzz of every front end: each seed input is
//! mutated a few hundred times (flipped, inserted and deleted bytes,
//! truncations, repeated spans, numbers swapped for extremes) from a fixed
//! seed, and each parser must answer with a value or an error, never a
//! panic. A crash found here is a reproducer: its seed and case number
//! are in the failure message.

mod common;

use common::mesh_files::ell;
use legolizer::config::{Settings, load_inventory};
use legolizer::input::{LoadOptions, load};
use legolizer::mesh::{References, load_obj};
use legolizer::mesh::{ascii_ply, ascii_stl, binary_ply, binary_stl, glb, gltf_buffer, gltf_json};
use legolizer::voxel::io::{self, VoxelFormat};
use rand::rngs::Xoshiro256PlusPlus;
use rand::{RngExt, SeedableRng};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};

const CASES: u64 = 1000;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join("legolizer-fuzz").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

const EXTREMES: [&str; 8] = [
    "0",
    "-1",
    "4294967295",
    "18446744073709551615",
    "1e308",
    "nan",
    "-0",
    "65536",
];

/// One mutation of `input`, chosen by `rng`.
fn mutate(input: &[u8], rng: &mut Xoshiro256PlusPlus) -> Vec<u8> {
    let mut out = input.to_vec();
    for _ in 0..rng.random_range(1..4) {
        let len = out.len().max(1);
        let at = rng.random_range(0..len);
        match rng.random_range(0..6) {
            0 if !out.is_empty() => {
                let i = at.min(out.len() - 1);
                out[i] ^= 1 << rng.random_range(0..8);
            }
            1 => out.insert(at.min(out.len()), rng.random()),
            2 if !out.is_empty() => {
                let end = (at + rng.random_range(1..16)).min(out.len());
                out.drain(at.min(end)..end);
            }
            3 => out.truncate(at),
            4 if !out.is_empty() => {
                let end = (at + rng.random_range(1..32)).min(out.len());
                let span = out[at.min(end)..end].to_vec();
                let to = rng.random_range(0..=out.len());
                out.splice(to..to, span);
            }
            _ => {
                // A number in the text becomes an extreme one.
                let text = String::from_utf8_lossy(&out).to_string();
                let starts: Vec<usize> = text
                    .char_indices()
                    .filter(|(i, c)| {
                        c.is_ascii_digit() && (*i == 0 || !text.as_bytes()[i - 1].is_ascii_digit())
                    })
                    .map(|(i, _)| i)
                    .collect();
                if let Some(&s) = starts.get(rng.random_range(0..starts.len().max(1))) {
                    let e = text[s..]
                        .find(|c: char| !c.is_ascii_digit())
                        .map_or(text.len(), |n| s + n);
                    let pick = EXTREMES[rng.random_range(0..EXTREMES.len())];
                    out = format!("{}{pick}{}", &text[..s], &text[e..]).into_bytes();
                }
            }
        }
    }
    out
}

/// Feeds `CASES` mutations of `seed_input`, written to `file`, to `parse`.
fn fuzz(name: &str, seed_input: &[u8], file: &Path, parse: impl Fn(&Path)) {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(0x1E60 ^ name.len() as u64);
    for case in 0..CASES {
        let bytes = mutate(seed_input, &mut rng);
        std::fs::write(file, &bytes).unwrap();
        let outcome = catch_unwind(AssertUnwindSafe(|| parse(file)));
        assert!(
            outcome.is_ok(),
            "{name}: case {case} panicked on {} bytes: {:?}",
            bytes.len(),
            String::from_utf8_lossy(&bytes[..bytes.len().min(200)])
        );
    }
}

fn asset(name: &str) -> Vec<u8> {
    std::fs::read(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("assets/models")
            .join(name),
    )
    .unwrap()
}

#[test]
fn obj_and_mtl() {
    let dir = scratch("obj");
    std::fs::write(dir.join("figure.mtl"), asset("figure.mtl")).unwrap();
    fuzz("obj", &asset("figure.obj"), &dir.join("m.obj"), |p| {
        let _ = load_obj(p, None, References::Anywhere);
    });
    let obj = dir.join("figure.obj");
    std::fs::write(&obj, asset("figure.obj")).unwrap();
    fuzz("mtl", &asset("figure.mtl"), &dir.join("figure.mtl"), |_| {
        let _ = load_obj(&obj, None, References::Anywhere);
    });
}

#[test]
fn stl_ply_and_gltf() {
    let dir = scratch("meshes");
    let m = ell(false);
    let options = LoadOptions {
        max_cells: 1 << 22,
        object: None,
        references: References::Anywhere,
    };
    // The .gltf's buffer, beside it, as its seed names it.
    std::fs::write(dir.join("m.bin"), gltf_buffer(&m)).unwrap();
    let seeds: [(&str, Vec<u8>); 6] = [
        ("stl", binary_stl(&m)),
        ("stl", ascii_stl(&m).into_bytes()),
        ("ply", ascii_ply(&m, Some([1, 2, 3])).into_bytes()),
        ("ply", binary_ply(&m)),
        ("glb", glb(&m)),
        (
            "gltf",
            gltf_json(&m, Some("m.bin"), [0.8, 0.1, 0.1, 1.0], None).into_bytes(),
        ),
    ];
    for (n, (ext, bytes)) in seeds.iter().enumerate() {
        fuzz(
            &format!("{ext}{n}"),
            bytes,
            &dir.join(format!("m.{ext}")),
            |p| {
                let _ = load(p, options);
            },
        );
    }
}

#[test]
fn voxel_files() {
    let dir = scratch("voxels");
    let budget = 1 << 22;
    fuzz("vox", &asset("toadstool.vox"), &dir.join("m.vox"), |p| {
        let _ = io::read(p, VoxelFormat::MagicaVoxel, budget, None);
    });
    let model = io::read(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/models/toadstool.vox"),
        VoxelFormat::MagicaVoxel,
        budget,
        None,
    )
    .unwrap();
    for (format, ext) in [(VoxelFormat::Binvox, "binvox"), (VoxelFormat::Json, "json")] {
        let bytes = io::encode(&model, format, Path::new("x")).unwrap();
        fuzz(ext, &bytes, &dir.join(format!("m.{ext}")), |p| {
            let _ = io::read(p, format, budget, None);
        });
    }
}

#[test]
fn config_library_palette_and_inventories() {
    let dir = scratch("config");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = std::fs::read(root.join("config/default.ron")).unwrap();
    std::fs::create_dir_all(dir.join("bricks")).unwrap();
    std::fs::write(
        dir.join("bricks/basic.ron"),
        std::fs::read(root.join("config/bricks/basic.ron")).unwrap(),
    )
    .unwrap();
    fuzz("config", &config, &dir.join("c.ron"), |p| {
        let _ = Settings::load(p);
    });
    let cfg = dir.join("lib-test.ron");
    std::fs::write(&cfg, &config).unwrap();
    fuzz(
        "library",
        &std::fs::read(root.join("config/bricks/basic.ron")).unwrap(),
        &dir.join("bricks/basic.ron"),
        |_| {
            let _ = Settings::load(&cfg);
        },
    );
    let settings = Settings::embedded_default();
    let palette_cfg = dir.join("palette-test.ron");
    std::fs::write(
        &palette_cfg,
        String::from_utf8(config.clone())
            .unwrap()
            .replace("palette: None,", "palette: \"p.ron\","),
    )
    .unwrap();
    fuzz(
        "palette",
        &std::fs::read(root.join("config/colors/lego-solid.ron")).unwrap(),
        &dir.join("p.ron"),
        |_| {
            let _ = Settings::load(&palette_cfg);
        },
    );
    let inventories: [(&str, Vec<u8>); 3] = [
        ("ron", std::fs::read(root.join("config/inventories/lego-5623x2.ron")).unwrap()),
        ("csv", b"Part,Color,Quantity,Is Spare\n3001,4,12,False\n3004,15,3,False\n3023,4,8,False\n".to_vec()),
        ("xml", b"<INVENTORY>\n<ITEM><ITEMTYPE>P</ITEMTYPE><ITEMID>3004</ITEMID><COLOR>5</COLOR><MINQTY>7</MINQTY></ITEM>\n</INVENTORY>\n".to_vec()),
    ];
    for (ext, bytes) in inventories {
        fuzz(ext, &bytes, &dir.join(format!("inv.{ext}")), |p| {
            let _ = load_inventory(p, &settings.library, &settings.full_palette);
        });
    }
}

#[test]
fn analyze_models_and_their_forces() {
    let dir = scratch("analyze");
    let s = Settings::embedded_default();
    // A small MPD: a turned 1x4, a plate, a submodel with a 2x4 on them.
    let mpd = b"0 FILE main.ldr\n\
        1 4 0 0 -40 0 0 1 0 1 0 -1 0 0 3010.dat\n\
        1 4 10 -8 -60 1 0 0 0 1 0 0 0 1 3022.dat\n\
        1 16 0 -8 0 1 0 0 0 1 0 0 0 1 sub.ldr\n\
        0 NOFILE\n\
        0 FILE sub.ldr\n\
        1 1 30 -24 -60 1 0 0 0 1 0 0 0 1 3001.dat\n";
    let json = br#"{"bricks": [{"pos": [0, 0, 0], "dims": [2, 1, 4], "part": "3001"}, {"pos": [1, 1, 1], "dims": [2, 1, 2], "part": "3003"}, {"pos": [2, 2, 0], "dims": [4, 1, 1], "part": "3010"}]}"#;
    for (name, bytes) in [("mpd", &mpd[..]), ("json", &json[..])] {
        fuzz(name, bytes, &dir.join(format!("m.{name}")), |p| {
            if let Ok(m) = legolizer::stability::ldraw_model::read_model(p, &s.library, &s.physics)
                && m.bodies.len() <= 64
            {
                for support in [
                    legolizer::config::Support::Table,
                    legolizer::config::Support::Baseplate,
                ] {
                    let _ = legolizer::stability::analyze(
                        &m.bodies,
                        support,
                        &s.physics,
                        legolizer::stability::Exactness::Bound,
                    );
                }
            }
        });
    }
}
