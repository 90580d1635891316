//! Moving a layout between the world and plain data, for the passes that
//! work on the whole sculpture at once (refinement).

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
/// the pointer matrix is rebuilt. Returns how many entities changed.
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
    let mut occupancy = Occupancy::new(layout.dims);
    let mut changed = 0;
    for brick in &layout.bricks {
        let entity = match existing.remove(brick) {
            Some(e) => e,
            None => {
                changed += 1;
                world.spawn(BrickBundle::new(*brick)).id()
            }
        };
        occupancy.fill(brick.cells(), Some(entity));
    }
    for (_, entity) in existing {
        changed += 1;
        world.despawn(entity);
    }
    world.insert_resource(occupancy);
    changed
}
