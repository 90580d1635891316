//! What LDraw files are made of, for the writers (`instruct::ldraw`) and
//! the reader and heat map of `analyze` (`stability::ldraw_model`): its
//! units and its text lines.

/// LDraw units per stud along x and z.
pub const LDU_PER_STUD: i32 = 20;
/// LDraw units per plate height (a brick is three plates, 24).
pub const LDU_PER_PLATE: i32 = 8;

/// Text for one LDraw line: control characters (a newline would start a
/// line of its own, even a part line) become spaces.
pub fn one_line(text: &str) -> String {
    text.chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect()
}
