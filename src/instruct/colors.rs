//! The colours the project writes: LDraw codes with their names and the
//! matching BrickLink colour ids, for the parts list and the wanted list.

/// (LDraw code, name, BrickLink colour id).
pub const PALETTE: [(u16, &str, u32); 11] = [
    (0, "Black", 11),
    (1, "Blue", 7),
    (2, "Green", 6),
    (4, "Red", 5),
    (14, "Yellow", 3),
    (15, "White", 1),
    (19, "Tan", 2),
    (25, "Orange", 4),
    (70, "Reddish Brown", 88),
    (71, "Light Bluish Gray", 86),
    (72, "Dark Bluish Gray", 85),
];

pub fn name(ldraw: u16) -> Option<&'static str> {
    PALETTE.iter().find(|c| c.0 == ldraw).map(|c| c.1)
}

pub fn bricklink(ldraw: u16) -> Option<u32> {
    PALETTE.iter().find(|c| c.0 == ldraw).map(|c| c.2)
}
