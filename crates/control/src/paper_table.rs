//! The paper's fuzzy rule table (Table 2) as data.

use serde::{Deserialize, Serialize};

/// The seven linguistic values of Eq. 11, on the quantised universe {−3 … 3} of Eq. 10.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Linguistic {
    /// Negative big (−3).
    NB,
    /// Negative medium (−2).
    NM,
    /// Negative small (−1).
    NS,
    /// Zero (0); the paper writes ZE.
    ZE,
    /// Positive small (1).
    PS,
    /// Positive medium (2).
    PM,
    /// Positive big (3).
    PB,
}

impl Linguistic {
    /// All values, NB first; the position is the `.fis` MF index minus 1.
    pub const ALL: [Self; 7] = [
        Self::NB,
        Self::NM,
        Self::NS,
        Self::ZE,
        Self::PS,
        Self::PM,
        Self::PB,
    ];

    /// The label as printed (`NB` … `PB`).
    pub fn label(self) -> &'static str {
        ["NB", "NM", "NS", "ZE", "PS", "PM", "PB"][self.position()]
    }

    /// Parses a label; `ZO` is accepted for `ZE`.
    pub fn from_label(s: &str) -> Option<Self> {
        match s {
            "ZO" => Some(Self::ZE),
            _ => Self::ALL.into_iter().find(|l| l.label() == s),
        }
    }

    /// Position in [`Linguistic::ALL`] (0 … 6).
    pub fn position(self) -> usize {
        self as usize
    }

    /// The quantised level, −3 … 3 (Eq. 10).
    pub fn level(self) -> f64 {
        self.position() as f64 - 3.0
    }

    /// 1-based `.fis` membership-function index.
    pub fn fis_index(self) -> i32 {
        self.position() as i32 + 1
    }
}

use Linguistic::{NB, NM, NS, PB, PM, PS, ZE};

/// Table 2 of the paper, indexed `[E][output][EC]`: E = NB … PB, output = F_p1 (foot),
/// F_p2 (calf), F_p3 (thigh), EC = NB … PB.
///
/// Source: Table 2, printed as seven groups of three rows, one group per value of E in the order
/// NB, NM, NS, ZE, PS, PM, PB; the three rows of a group are the consequents for F_p1, F_p2, F_p3;
/// the seven columns are EC = NB … PB. Rows transcribed in the printed order (21 rows).
pub const TABLE2: [[[Linguistic; 7]; 3]; 7] = [
    // E = NB
    [
        [PM, PM, PM, PS, PS, ZE, ZE],
        [PB, PB, PM, PS, ZE, ZE, ZE],
        [PB, PB, PB, PM, PM, PS, ZE],
    ],
    // E = NM
    [
        [PM, PM, PS, PS, ZE, ZE, ZE],
        [PB, PM, PM, PM, PS, ZE, ZE],
        [PB, PB, PM, PM, PS, ZE, ZE],
    ],
    // E = NS
    [
        [PS, PS, PS, ZE, ZE, ZE, ZE],
        [PS, PS, PS, ZE, ZE, ZE, NS],
        [PB, PM, PM, PS, PS, ZE, ZE],
    ],
    // E = ZE
    [
        [PS, PS, ZE, ZE, ZE, ZE, ZE],
        [PS, PS, ZE, ZE, NS, NS, NM],
        [PB, PM, PS, ZE, NS, NM, NB],
    ],
    // E = PS
    [
        [NM, NS, ZE, ZE, ZE, ZE, NS],
        [PS, ZE, ZE, NS, NS, NM, NM],
        [ZE, ZE, ZE, NS, NM, NM, NB],
    ],
    // E = PM
    [
        [NS, ZE, ZE, ZE, NS, NS, NM],
        [ZE, ZE, NS, NM, NM, NM, NB],
        [ZE, ZE, NS, NM, NM, NB, NB],
    ],
    // E = PB
    [
        [ZE, ZE, NS, NS, NS, NM, NM],
        [ZE, NS, NM, NM, NM, NB, NB],
        [ZE, NS, NM, NM, NB, NB, NB],
    ],
];
