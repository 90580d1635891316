//! Where the surface colour of each visible voxel comes from: the closest
//! point of the mesh to the voxel's centre, or a voxel model's own colour.
//!
//! The closest point, not an average over the triangle pieces inside the
//! voxel: a voxel across a material boundary (an eye, a stripe) then takes
//! one of the two colours the model really has, where an average would be
//! a mix that matches neither and often lands on a third LEGO colour. The
//! closest point is also exact, cheap (a bucketed search near the
//! surface) and reproducible (ties go to the lowest triangle).

use crate::color::SurfaceSample;
use crate::mesh::{SurfaceLookup, TriangleMesh};
use crate::voxel::{GridSpec, VoxelGrid};
use bevy::platform::collections::HashMap;
use glam::{IVec3, UVec3};

/// What the model says about the colour of its surface.
#[derive(Debug, Clone, Default)]
pub enum SurfaceSource {
    /// No colour at all: the sculpture comes out in the default colour.
    #[default]
    None,
    /// A mesh placed on the grid (already turned y-up).
    Mesh(TriangleMesh),
    /// A voxel model's colour per cell of the grid `GridSpec` places (the
    /// grid as read: grounding, a base or a turn move the model's grid
    /// from it).
    Voxels(HashMap<UVec3, [u8; 3]>, GridSpec),
}

impl SurfaceSource {
    /// The colour source in words, for the summary and the report.
    pub fn describe(&self) -> &'static str {
        match self {
            Self::None => "none",
            Self::Mesh(m) if !m.has_color() => "none",
            Self::Mesh(m) if m.materials.iter().any(|m| m.texture.is_some()) => "texture",
            Self::Mesh(m) if !m.vertex_colors.is_empty() => "vertex colours",
            Self::Mesh(_) => "materials",
            Self::Voxels(c, _) if c.is_empty() => "none",
            Self::Voxels(..) => "voxel colours",
        }
    }
}

/// The voxels of `solid` with a face on the outside: an empty neighbour or
/// the edge of the grid. In layer, row, column order.
pub fn visible_cells(solid: &VoxelGrid) -> Vec<UVec3> {
    const SIDES: [IVec3; 6] = [
        IVec3::X,
        IVec3::NEG_X,
        IVec3::Y,
        IVec3::NEG_Y,
        IVec3::Z,
        IVec3::NEG_Z,
    ];
    solid
        .occupied()
        .filter(|c| {
            let c = c.as_ivec3();
            SIDES.iter().any(|&d| !solid.get_signed(c + d))
        })
        .collect()
}

/// The source colour of each visible cell that has one.
pub fn sample_surface(
    source: &SurfaceSource,
    spec: &GridSpec,
    visible: &[UVec3],
) -> Vec<SurfaceSample> {
    match source {
        SurfaceSource::None => Vec::new(),
        SurfaceSource::Voxels(colors, read) => visible
            .iter()
            .filter_map(|c| {
                let centre = spec.origin + (c.as_dvec3() + 0.5) * spec.voxel_size;
                let at = read.to_grid(centre).floor();
                let cell = (at.cmpge(glam::DVec3::ZERO).all()).then(|| at.as_uvec3())?;
                colors.get(&cell).map(|&rgb| SurfaceSample {
                    cell: c.as_ivec3(),
                    rgb,
                })
            })
            .collect(),
        SurfaceSource::Mesh(mesh) => {
            if !mesh.has_color() {
                return Vec::new();
            }
            let lookup = SurfaceLookup::new(mesh, spec.voxel_size.max_element());
            visible
                .iter()
                .filter_map(|c| {
                    let centre = spec.origin + (c.as_dvec3() + 0.5) * spec.voxel_size;
                    let (t, w) = lookup.nearest(centre)?;
                    let rgb = mesh.color_at(t, w)?;
                    Some(SurfaceSample {
                        cell: c.as_ivec3(),
                        rgb,
                    })
                })
                .collect()
        }
    }
}
