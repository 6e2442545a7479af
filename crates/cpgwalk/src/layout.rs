//! The row layout: the one named schema of a trajectory row (`trajectory.csv`, the live row of
//! [`crate::Sim::row`], the wasm row and pose buffers, the Python arrays and the viewer).
//!
//! A row is a list of [`Column`]s, each with a name, a unit and a [`Group`]. A network's row is
//! `t`, then the PG columns ([`PG_COLUMNS`]) of every PG; a walker's row is `t`, the body
//! points ([`POINTS`], each as `NAME_x, NAME_y`), the joint angles, the stance foot, the toe
//! contacts, the ground under each toe, the PG columns of its four PGs, and their live `c, k, b`.
//! The walker's *pose* ([`Layout::pose`]) is the part of a row a figure is drawn from: the body
//! points, then the contact flags. Nothing outside the core indexes a row by number: every
//! reader looks a column up here by name, or asks for a group's range.

use crate::model::Model;
use crate::walker::{FOOT_NAMES, PG_NAMES};
use serde::Serialize;
use std::ops::Range;

/// Per-PG columns of a trajectory, after the PG's name and a dot.
pub const PG_COLUMNS: [&str; 8] = ["x1", "x2", "v1", "v2", "out", "theta", "omega", "f"];

/// Units of [`PG_COLUMNS`] (the neuron states and θ_out are angles in rad, as in docs/model.md §1).
pub const PG_UNITS: [&str; 8] = ["rad", "rad", "rad", "rad", "rad", "rad", "rad/s", "rad"];

/// The walker's body points, in row and pose order (each written as `NAME_x, NAME_y`, m).
/// `toe_*` is the tip of the foot, `heel_*` its back end, `ankle_*` the shank's lower end; with
/// point feet (`[walker.body] feet = false`) heel and ankle are the toe.
pub const POINTS: [&str; 15] = ["hip", "knee_l", "knee_r", "toe_l", "toe_r", "neck", "head", "elbow_l", "elbow_r", "hand_l", "hand_r", "heel_l", "heel_r", "ankle_l", "ankle_r"];

/// The walker's joint angles, in row order (rad; hips and shoulders from the downward vertical,
/// + forward; knees and elbows as flexions; ankles + = dorsiflexion, 0 with point feet; trunk: the torso from the upward
/// vertical, + = leaning forward).
pub const ANGLES: [&str; 11] = ["hip_l", "hip_r", "knee_l", "knee_r", "shoulder_l", "shoulder_r", "elbow_l", "elbow_r", "ankle_l", "ankle_r", "trunk"];

/// The walker's live PG parameters written after the PG columns (`PG.c`, `PG.k`, `PG.b`).
pub const PARAMS: [(&str, &str); 3] = [("c", "rad"), ("k", "N·m/rad"), ("b", "N·m·s/rad")];

/// What a column is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Group {
    /// Time, s.
    Time,
    /// A body point coordinate (`NAME_x` or `NAME_y`), m.
    Points,
    /// A joint angle, rad.
    Angles,
    /// The stance foot (0 = left, 1 = right; written `l`/`r`) and the toe contact flags (0/1).
    Contacts,
    /// Ground height under a toe, m.
    Ground,
    /// A PG's state, output, joint and feedback (`PG.x1 … PG.f`).
    PgStates,
    /// A PG's live parameters (`PG.c`, `PG.k`, `PG.b`).
    PgParams,
}

/// One column of a row.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Column {
    /// Name, as in the CSV header.
    pub name: String,
    /// Unit (`""` for a flag or a label).
    pub unit: &'static str,
    /// What it is.
    pub group: Group,
    /// Labels the CSV writes instead of the value `v` (`labels[v]`), if any (the stance foot).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub labels: Option<&'static [&'static str]>,
}

/// The columns of a row, in order.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Layout {
    /// Every column.
    pub columns: Vec<Column>,
    /// Column names of the pose (a walker; empty for a network): the body points as `NAME_x,
    /// NAME_y`, then `contact_l, contact_r`.
    pub pose: Vec<String>,
}

fn col(name: impl Into<String>, unit: &'static str, group: Group) -> Column {
    Column { name: name.into(), unit, group, labels: None }
}

fn pg_columns(names: impl IntoIterator<Item = impl AsRef<str>>, out: &mut Vec<Column>) {
    for pg in names {
        out.extend(PG_COLUMNS.iter().zip(PG_UNITS).map(|(v, u)| col(format!("{}.{v}", pg.as_ref()), u, Group::PgStates)));
    }
}

impl Layout {
    /// The row of a network: `t`, then `NAME.x1 … NAME.f` for every PG.
    pub fn network(model: &Model) -> Layout {
        let mut columns = vec![col("t", "s", Group::Time)];
        pg_columns(model.pgs.iter().map(|p| p.name.as_str()), &mut columns);
        Layout { columns, pose: Vec::new() }
    }

    /// The row of the walker.
    pub fn walker() -> Layout {
        let mut c = vec![col("t", "s", Group::Time)];
        for p in POINTS {
            c.extend([col(format!("{p}_x"), "m", Group::Points), col(format!("{p}_y"), "m", Group::Points)]);
        }
        c.extend(ANGLES.iter().map(|a| col(*a, "rad", Group::Angles)));
        c.push(Column { labels: Some(&FOOT_NAMES), ..col("stance", "", Group::Contacts) });
        c.extend(["contact_l", "contact_r"].map(|n| col(n, "", Group::Contacts)));
        c.extend(["ground_l", "ground_r"].map(|n| col(n, "m", Group::Ground)));
        pg_columns(PG_NAMES, &mut c);
        for pg in PG_NAMES {
            c.extend(PARAMS.iter().map(|(v, u)| col(format!("{pg}.{v}"), u, Group::PgParams)));
        }
        let mut pose: Vec<String> = POINTS.iter().flat_map(|p| [format!("{p}_x"), format!("{p}_y")]).collect();
        pose.extend(["contact_l".to_string(), "contact_r".to_string()]);
        Layout { columns: c, pose }
    }

    /// The layout of a compiled scenario of either kind.
    pub fn of(c: &crate::Compiled) -> Layout {
        match c {
            crate::Compiled::Network(m) => Layout::network(m),
            crate::Compiled::Walker(_) => Layout::walker(),
        }
    }

    /// Number of values in a row.
    pub fn len(&self) -> usize {
        self.columns.len()
    }

    /// Whether the row has no columns (never, for a compiled scenario).
    pub fn is_empty(&self) -> bool {
        self.columns.is_empty()
    }

    /// Column names, in order (the CSV header).
    pub fn names(&self) -> Vec<String> {
        self.columns.iter().map(|c| c.name.clone()).collect()
    }

    /// Index of the column `name`.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c.name == name)
    }

    /// The columns of group `g` (they are contiguous; an empty range at 0 if there are none).
    pub fn group(&self, g: Group) -> Range<usize> {
        let start = self.columns.iter().position(|c| c.group == g);
        let end = self.columns.iter().rposition(|c| c.group == g);
        match (start, end) {
            (Some(a), Some(b)) => a..b + 1,
            _ => 0..0,
        }
    }

    /// The columns written as labels, as the CSV writer takes them: `(index, labels)`.
    pub fn labels(&self) -> Vec<(usize, &'static [&'static str])> {
        self.columns.iter().enumerate().filter_map(|(i, c)| c.labels.map(|l| (i, l))).collect()
    }

    /// Row indices of the pose values, in pose order (empty for a network).
    pub fn pose_indices(&self) -> Vec<usize> {
        self.pose.iter().filter_map(|n| self.index(n)).collect()
    }

    /// Number of values in a pose.
    pub fn pose_len(&self) -> usize {
        self.pose.len()
    }
}

/// Copies the pose out of a row (`indices` from [`Layout::pose_indices`]) into `out`, as `f32`.
pub fn pose_of_row(row: &[f64], indices: &[usize], out: &mut [f32]) {
    for (o, &i) in out.iter_mut().zip(indices) {
        *o = row[i] as f32;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn walker_groups_are_contiguous_and_named() {
        let l = Layout::walker();
        assert_eq!(l.group(Group::Time), 0..1);
        assert_eq!(l.group(Group::Points).len(), 2 * POINTS.len());
        assert_eq!(l.group(Group::Angles).len(), ANGLES.len());
        assert_eq!(l.group(Group::PgStates).len(), 4 * PG_COLUMNS.len());
        assert_eq!(l.group(Group::PgParams).len(), 4 * PARAMS.len());
        for g in [Group::Time, Group::Points, Group::Angles, Group::Contacts, Group::Ground, Group::PgStates, Group::PgParams] {
            let r = l.group(g);
            assert!(l.columns[r.clone()].iter().all(|c| c.group == g), "{g:?} is not contiguous");
        }
        let sum: usize = [Group::Time, Group::Points, Group::Angles, Group::Contacts, Group::Ground, Group::PgStates, Group::PgParams].iter().map(|g| l.group(*g).len()).sum();
        assert_eq!(sum, l.len());
        assert_eq!(l.labels(), vec![(l.index("stance").unwrap(), &FOOT_NAMES[..])]);
        assert_eq!(l.pose_len(), 2 * POINTS.len() + 2);
        let _points_in_pose_order: [crate::vec2::Vec2; POINTS.len()] = crate::body::Pose::default().points();
        let _angles_in_row_order: [f64; ANGLES.len()] = crate::body::Angles::default().values();
        assert_eq!(l.pose_indices().len(), l.pose_len());
        let names = l.names();
        let mut unique = names.clone();
        unique.sort();
        unique.dedup();
        assert_eq!(unique.len(), names.len(), "column names are unique");
    }
}
