//! PLY, ASCII and binary little and big endian, through `ply-rs-bw`: the
//! maintained fork of `ply-rs`, which caps what it allocates ahead from a
//! header's counts (so a header that lies is an error, never a huge
//! allocation) and fills our own vertex and face structs without a map
//! per element. Per-vertex or per-face colours (`red`, `green`, `blue`, as
//! 0..255 integers or 0..1 floats) are kept.

use super::{Material, MeshError, TriangleMesh};
use glam::DVec3;
use ply_rs_bw::parser::{Parser, Reader};
use ply_rs_bw::ply::{Property, PropertyAccess};
use std::io::Cursor;
use std::path::Path;

#[derive(Default)]
struct PlyVertex {
    at: [f64; 3],
    rgb: [Option<f32>; 3],
}

#[derive(Default)]
struct PlyFace {
    corners: Vec<u32>,
    rgb: [Option<f32>; 3],
}

/// Skips any element other than vertices and faces.
struct Ignored;

impl PropertyAccess for Ignored {
    fn new() -> Self {
        Ignored
    }
}

/// A scalar as f64, and a colour channel scaled to 0..1.
fn scalar(p: &Property) -> Option<f64> {
    Some(match *p {
        Property::Char(v) => v as f64,
        Property::UChar(v) => v as f64,
        Property::Short(v) => v as f64,
        Property::UShort(v) => v as f64,
        Property::Int(v) => v as f64,
        Property::UInt(v) => v as f64,
        Property::Float(v) => v as f64,
        Property::Double(v) => v,
        _ => return None,
    })
}

fn channel(p: &Property) -> Option<f32> {
    let v = scalar(p)? as f32;
    Some(match p {
        Property::Float(_) | Property::Double(_) => v,
        _ => v / 255.0,
    })
}

fn color_slot(name: &str) -> Option<usize> {
    match name {
        "red" | "r" | "diffuse_red" => Some(0),
        "green" | "g" | "diffuse_green" => Some(1),
        "blue" | "b" | "diffuse_blue" => Some(2),
        _ => None,
    }
}

impl PropertyAccess for PlyVertex {
    fn new() -> Self {
        Self::default()
    }

    fn set_property(&mut self, name: &str, p: Property) -> ply_rs_bw::ply::PropertyAccessResult {
        match name {
            "x" => self.at[0] = scalar(&p).unwrap_or(f64::NAN),
            "y" => self.at[1] = scalar(&p).unwrap_or(f64::NAN),
            "z" => self.at[2] = scalar(&p).unwrap_or(f64::NAN),
            other => {
                if let Some(slot) = color_slot(other) {
                    self.rgb[slot] = channel(&p);
                }
            }
        }
        ply_rs_bw::ply::PropertyAccessResult::Set
    }
}

impl PropertyAccess for PlyFace {
    fn new() -> Self {
        Self::default()
    }

    fn set_property(&mut self, name: &str, p: Property) -> ply_rs_bw::ply::PropertyAccessResult {
        if name == "vertex_indices" || name == "vertex_index" {
            self.corners = match p {
                Property::ListChar(v) => v.iter().map(|&i| i as u32).collect(),
                Property::ListUChar(v) => v.iter().map(|&i| i as u32).collect(),
                Property::ListShort(v) => v.iter().map(|&i| i as u32).collect(),
                Property::ListUShort(v) => v.iter().map(|&i| i as u32).collect(),
                Property::ListInt(v) => v.iter().map(|&i| i as u32).collect(),
                Property::ListUInt(v) => v,
                _ => Vec::new(),
            };
        } else if let Some(slot) = color_slot(name) {
            self.rgb[slot] = channel(&p);
        }
        ply_rs_bw::ply::PropertyAccessResult::Set
    }
}

/// Reads a PLY mesh (ASCII or binary) with its vertex or face colours.
pub fn load_ply(path: &Path, bytes: &[u8]) -> Result<TriangleMesh, MeshError> {
    let bad = |e: ply_rs_bw::parser::ParseError| MeshError::parse(path, "PLY", e.to_string());
    let mut reader = Reader::new(Cursor::new(bytes));
    let header = Parser::<Ignored>::new()
        .read_header(&mut reader)
        .map_err(bad)?;
    let (mut vertices, mut faces): (Vec<PlyVertex>, Vec<PlyFace>) = (Vec::new(), Vec::new());
    for (name, element) in header.elements.iter() {
        match name.as_str() {
            "vertex" => {
                vertices = Parser::<PlyVertex>::new()
                    .read_payload_for_element(&mut reader, element, &header)
                    .map_err(bad)?;
            }
            "face" => {
                faces = Parser::<PlyFace>::new()
                    .read_payload_for_element(&mut reader, element, &header)
                    .map_err(bad)?;
            }
            _ => {
                Parser::<Ignored>::new()
                    .read_payload_for_element(&mut reader, element, &header)
                    .map_err(bad)?;
            }
        }
    }
    let positions: Vec<DVec3> = vertices.iter().map(|v| DVec3::from_array(v.at)).collect();
    let mut triangles = Vec::new();
    let mut face_color = Vec::new();
    for (n, f) in faces.iter().enumerate() {
        if let Some(&i) = f.corners.iter().find(|&&i| i as usize >= positions.len()) {
            return Err(MeshError::parse(
                path,
                "PLY",
                format!(
                    "face {n} uses vertex {i}, but there are {} vertices",
                    positions.len()
                ),
            ));
        }
        // Polygons become fans.
        for k in 1..f.corners.len().saturating_sub(1) {
            triangles.push([f.corners[0], f.corners[k], f.corners[k + 1]]);
            face_color.push(f.rgb);
        }
    }
    let full = |c: [Option<f32>; 3]| Some([c[0]?, c[1]?, c[2]?]);
    let mut materials = Vec::new();
    let material: Vec<Option<u32>> = face_color
        .iter()
        .map(|&c| {
            full(c).map(|rgb| {
                let id = materials
                    .iter()
                    .position(|m: &Material| m.diffuse == rgb)
                    .unwrap_or_else(|| {
                        materials.push(Material {
                            name: format!("face-colour-{}", materials.len()),
                            diffuse: rgb,
                            texture: None,
                        });
                        materials.len() - 1
                    });
                id as u32
            })
        })
        .collect();
    let mut mesh = TriangleMesh::from_painted_triangles(positions, triangles, material);
    mesh.materials = materials;
    if vertices.iter().any(|v| full(v.rgb).is_some()) {
        mesh.vertex_colors = vertices.iter().map(|v| full(v.rgb)).collect();
    }
    Ok(mesh)
}
