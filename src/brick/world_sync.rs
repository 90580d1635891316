//! Moving a layout between the world and plain data, for the stages that
//! work on the whole sculpture at once (refinement, connect, stability, the
//! build order) and for whoever reads the finished layout.

use super::{Brick, BrickBundle, BrickColor, BrickDims, GridPos, Layout, LayoutIndex, Occupancy};
use bevy::platform::collections::HashMap;
use bevy::prelude::*;

/// The world's bricks as an indexed layout.
pub fn world_layout(world: &mut World) -> LayoutIndex {
    let dims = world.resource::<Occupancy>().dims();
    let mut query = world.query::<(&GridPos, &BrickDims, &BrickColor)>();
    let bricks = query
        .iter(world)
        .map(|(p, d, c)| Brick {
            pos: p.0,
            dims: d.0,
            color: *c,
        })
        .collect();
    Layout { dims, bricks }.sorted().index()
}

/// Makes the world hold exactly `layout`'s bricks: unchanged bricks keep
/// their entities (and components), the rest are despawned or spawned, and
/// the pointer matrix is updated where they were. Returns how many entities
/// changed.
pub fn sync_world(world: &mut World, layout: &Layout) -> usize {
    let mut query = world.query::<(Entity, &GridPos, &BrickDims, &BrickColor)>();
    let mut existing: HashMap<Brick, Entity> = query
        .iter(world)
        .map(|(e, p, d, c)| {
            (
                Brick {
                    pos: p.0,
                    dims: d.0,
                    color: *c,
                },
                e,
            )
        })
        .collect();
    let mut kept = Vec::new();
    let mut spawned = Vec::new();
    for brick in &layout.bricks {
        match existing.remove(brick) {
            Some(e) => kept.push((*brick, e)),
            None => spawned.push((*brick, world.spawn(BrickBundle::new(*brick)).id())),
        }
    }
    let changed = spawned.len() + existing.len();
    // The pointer matrix changes only under the bricks that changed, so a
    // round that re-tiles a few bricks does not rebuild a grid of millions;
    // it is built whole only when there is none of the layout's size.
    let mut occupancy = match world.remove_resource::<Occupancy>() {
        Some(o) if o.dims() == layout.dims => o,
        _ => {
            let mut o = Occupancy::new(layout.dims);
            for (brick, entity) in &kept {
                o.place(brick, *entity);
            }
            o
        }
    };
    for (brick, entity) in existing {
        occupancy.remove(&brick);
        world.despawn(entity);
    }
    for (brick, entity) in spawned {
        occupancy.place(&brick, entity);
    }
    world.insert_resource(occupancy);
    changed
}
