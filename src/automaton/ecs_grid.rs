//! The world seen through the rules' traits: the pointer matrix gives the
//! entity at a voxel, the query gives its brick.

use crate::brick::{
    ActiveLayer, Brick, BrickBundle, BrickColor, BrickDims, BrickGrid, BrickStore, GridPos,
    MergeFails, Occupancy, VoxelColors,
};
use bevy::ecs::system::SystemParam;
use bevy::platform::collections::HashMap;
use bevy::prelude::*;

/// The read-only view of every brick that the probe and score phases use.
pub type BrickQuery<'w, 's> =
    Query<'w, 's, (&'static GridPos, &'static BrickDims, &'static BrickColor)>;

/// The plain brick of a brick entity's components, for the rules.
pub fn brick_of(pos: &GridPos, dims: &BrickDims, color: &BrickColor) -> Brick {
    Brick {
        pos: pos.0,
        dims: dims.0,
        color: *color,
    }
}

/// Read access for the rules.
pub struct EcsGrid<'a, 'w, 's> {
    /// Which brick entity covers each voxel.
    pub occupancy: &'a Occupancy,
    /// The bricks' positions, sizes and colours.
    pub bricks: &'a BrickQuery<'w, 's>,
}

impl BrickGrid for EcsGrid<'_, '_, '_> {
    type Key = Entity;

    fn key_at(&self, c: IVec3) -> Option<Entity> {
        self.occupancy.get(c)
    }

    fn brick(&self, key: Entity) -> Brick {
        let (p, d, c) = self
            .bricks
            .get(key)
            .expect("the pointer matrix points at live bricks");
        brick_of(p, d, c)
    }
}

/// What phase 3 needs to change the world.
#[derive(SystemParam)]
pub struct BrickEdits<'w, 's> {
    /// Spawns and despawns brick entities.
    pub commands: Commands<'w, 's>,
    /// Which brick entity covers each voxel, kept in step with the spawns.
    pub occupancy: ResMut<'w, Occupancy>,
    /// The bricks, with the counters merge/split reads and writes.
    pub bricks: Query<
        'w,
        's,
        (
            &'static GridPos,
            &'static BrickDims,
            &'static BrickColor,
            &'static mut MergeFails,
        ),
    >,
}

/// Write access for the rules. Spawns and despawns are deferred commands,
/// so bricks made during this phase live in `fresh` until the commands
/// apply; the pointer matrix and the failure counts of existing bricks are
/// updated at once, so later merges of the same phase see them.
pub struct EcsStore<'a, 'w, 's> {
    edits: &'a mut BrickEdits<'w, 's>,
    fresh: HashMap<Entity, (Brick, u32)>,
    /// The layer being optimized: new bricks reaching into it are active.
    layer: i32,
}

impl<'a, 'w, 's> EcsStore<'a, 'w, 's> {
    /// A store that spawns the bricks it makes into the active `layer`.
    pub fn new(edits: &'a mut BrickEdits<'w, 's>, layer: i32) -> Self {
        Self {
            edits,
            layer,
            fresh: HashMap::default(),
        }
    }

    /// Writes the failure counts of the bricks made in this phase as
    /// components.
    pub fn finish(self) {
        for (entity, (_, fails)) in self.fresh {
            if fails > 0 {
                self.edits.commands.entity(entity).insert(MergeFails(fails));
            }
        }
    }

    /// Spawns a brick of this phase; it is active when it reaches into the
    /// active layer (a split tall brick's pieces above and below are not,
    /// so nothing outside the layer's snapshot window ever changes).
    fn spawn(&mut self, brick: Brick) -> Entity {
        // One bundle: inserting `ActiveLayer` afterwards would move the new
        // entity to a second archetype.
        let bundle = BrickBundle::new(brick);
        let entity = if brick.pos.y <= self.layer && self.layer < brick.end().y {
            self.edits.commands.spawn((bundle, ActiveLayer)).id()
        } else {
            self.edits.commands.spawn(bundle).id()
        };
        self.edits.occupancy.fill(brick.cells(), Some(entity));
        self.fresh.insert(entity, (brick, 0));
        entity
    }

    fn despawn(&mut self, entity: Entity) {
        let brick = self.brick(entity);
        self.edits.occupancy.fill(brick.cells(), None);
        self.fresh.remove(&entity);
        self.edits.commands.entity(entity).despawn();
    }
}

impl BrickGrid for EcsStore<'_, '_, '_> {
    type Key = Entity;

    fn key_at(&self, c: IVec3) -> Option<Entity> {
        self.edits.occupancy.get(c)
    }

    fn brick(&self, key: Entity) -> Brick {
        if let Some((b, _)) = self.fresh.get(&key) {
            return *b;
        }
        let (p, d, c, _) = self.edits.bricks.get(key).expect("live brick");
        brick_of(p, d, c)
    }
}

impl BrickStore for EcsStore<'_, '_, '_> {
    fn fails(&self, key: Entity) -> u32 {
        if let Some((_, f)) = self.fresh.get(&key) {
            return *f;
        }
        self.edits.bricks.get(key).map_or(0, |(_, _, _, f)| f.0)
    }

    fn set_fails(&mut self, key: Entity, fails: u32) {
        if let Some((_, f)) = self.fresh.get_mut(&key) {
            *f = fails;
        } else if let Ok((_, _, _, mut f)) = self.edits.bricks.get_mut(key) {
            f.0 = fails;
        }
    }

    fn merge(&mut self, a: Entity, b: Entity, merged: Brick) -> Entity {
        self.despawn(a);
        self.despawn(b);
        self.spawn(merged)
    }

    fn split(&mut self, key: Entity, colors: &VoxelColors) {
        let brick = self.brick(key);
        self.despawn(key);
        for c in brick.cells() {
            self.spawn(Brick::unit(c, colors.color_at(c)));
        }
    }
}

/// Spawns a brick outside phase 3 (initial layout, restoring a snapshot).
pub fn spawn_brick(commands: &mut Commands, occupancy: &mut Occupancy, brick: Brick) -> Entity {
    let entity = commands.spawn(BrickBundle::new(brick)).id();
    occupancy.fill(brick.cells(), Some(entity));
    entity
}
