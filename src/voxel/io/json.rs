//! The project's voxel JSON: dims, placement in model units (y up), the
//! occupied cells and, optionally, a colour per cell:
//!
//! ```json
//! {"dims": [2, 1, 1], "origin": [0, 0, 0], "voxel_size": [1, 1, 1],
//!  "cells": [[0, 0, 0], [1, 0, 0]], "colors": [[255, 0, 0], null]}
//! ```
//!
//! `colors`, when present, has one entry per cell: its sRGB colour, or
//! `null` for a cell without one. Files without it are read as before.

use super::{ReadError, VoxelModel};
use crate::voxel::budget::check_cells;
use crate::voxel::grid::{GridSpec, VoxelGrid};
use bevy::platform::collections::HashMap;
use glam::{DVec3, UVec3};
use serde::{Deserialize, Serialize};

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct VoxelJson {
    dims: [u32; 3],
    origin: [f64; 3],
    voxel_size: [f64; 3],
    cells: Vec<[u32; 3]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    colors: Option<Vec<Option<[u8; 3]>>>,
}

pub fn encode(model: &VoxelModel) -> Vec<u8> {
    let doc = VoxelJson {
        dims: model.spec.dims.to_array(),
        origin: model.spec.origin.to_array(),
        voxel_size: model.spec.voxel_size.to_array(),
        cells: model.grid.occupied().map(|c| c.to_array()).collect(),
        colors: (!model.colors.is_empty()).then(|| {
            model
                .grid
                .occupied()
                .map(|c| model.colors.get(&c).copied())
                .collect()
        }),
    };
    serde_json::to_vec(&doc).expect("voxel JSON serializes")
}

pub(super) fn parse(bytes: &[u8], max_cells: u64) -> Result<VoxelModel, ReadError> {
    let doc: VoxelJson = serde_json::from_slice(bytes).map_err(|e| e.to_string())?;
    let dims = UVec3::from_array(doc.dims);
    if dims.cmpeq(UVec3::ZERO).any() {
        return Err(format!("dims {:?} has a zero side", doc.dims).into());
    }
    check_cells(dims.as_u64vec3().to_array(), max_cells)?;
    let voxel_size = DVec3::from_array(doc.voxel_size);
    if !voxel_size.is_finite()
        || voxel_size.min_element() <= 0.0
        || !DVec3::from_array(doc.origin).is_finite()
    {
        return Err("origin and voxel_size must be finite, voxel_size positive".into());
    }
    if let Some(colors) = &doc.colors
        && colors.len() != doc.cells.len()
    {
        return Err(format!(
            "colors has {} entries but cells has {}: give one colour (or null) per cell",
            colors.len(),
            doc.cells.len()
        )
        .into());
    }
    let mut grid = VoxelGrid::new(dims);
    let mut colors = HashMap::new();
    for (n, c) in doc.cells.iter().enumerate() {
        let c = UVec3::from_array(*c);
        if c.cmpge(dims).any() {
            return Err(format!(
                "cell {n} at {:?} is outside dims {:?}",
                c.to_array(),
                doc.dims
            )
            .into());
        }
        grid.set(c, true);
        if let Some(rgb) = doc.colors.as_ref().and_then(|cs| cs[n]) {
            colors.insert(c, rgb);
        }
    }
    let spec = GridSpec {
        dims,
        origin: DVec3::from_array(doc.origin),
        voxel_size,
    };
    Ok(VoxelModel { spec, grid, colors })
}
