//! The tread: massless spring-dampers between belt and road (seed eq. 3.8),
//! arranged in blocks and voids along the circumference.

use serde::{Deserialize, Serialize};

use crate::error::Error;
use crate::request;
use crate::util::present::{number, present_or_null};

/// How a tread element loses energy: one law or the other, never both
/// (issue 27), so a request cannot carry a damper that is then ignored. In
/// the request JSON it is whichever of its two fields is given,
/// `damping_ns_per_m` or `loss_factor` (the parameter table's fields,
/// src/request/table.rs); both together are refused, neither is the damper.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "LossFields", into = "LossFields")]
pub enum TreadLoss {
    /// The seed's viscous damper d beside the spring, N·s/m (eq. 3.8,
    /// table 3.1: 5).
    Damper { damping_ns_per_m: f64 },
    /// A viscoelastic tread of loss factor η in place of the damper: each
    /// element a Kelvin chain fitted to k(1 + iη) over 10 Hz-10 kHz, with
    /// |k*| = k at 316 Hz ([`super::viscoelastic`]). No tan δ curve of a
    /// tread compound could be cited, so this is a sensitivity option, not
    /// a default.
    ConstantLoss { loss_factor: f64 },
}

impl Default for TreadLoss {
    fn default() -> Self {
        TreadLoss::Damper { damping_ns_per_m: 5.0 }
    }
}

/// [`TreadLoss`] as the request writes it.
#[derive(Serialize, Deserialize)]
struct LossFields {
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "present_or_null"
    )]
    damping_ns_per_m: Option<Option<f64>>,
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "present_or_null"
    )]
    loss_factor: Option<Option<f64>>,
}

impl From<TreadLoss> for LossFields {
    fn from(loss: TreadLoss) -> Self {
        match loss {
            TreadLoss::Damper { damping_ns_per_m } => LossFields {
                damping_ns_per_m: Some(Some(damping_ns_per_m)),
                loss_factor: None,
            },
            TreadLoss::ConstantLoss { loss_factor } => LossFields {
                damping_ns_per_m: None,
                loss_factor: Some(Some(loss_factor)),
            },
        }
    }
}

impl TryFrom<LossFields> for TreadLoss {
    type Error = String;
    fn try_from(f: LossFields) -> Result<Self, String> {
        let damping = number("run.tread.damping_ns_per_m", f.damping_ns_per_m)?;
        match (damping, number("run.tread.loss_factor", f.loss_factor)?) {
            (Some(_), Some(_)) => Err(
                "run.tread.loss_factor is a law in place of run.tread.damping_ns_per_m: give one or the other".into(),
            ),
            (None, Some(loss_factor)) => Ok(TreadLoss::ConstantLoss { loss_factor }),
            (Some(damping_ns_per_m), None) => Ok(TreadLoss::Damper { damping_ns_per_m }),
            (None, None) => Ok(TreadLoss::default()),
        }
    }
}

/// How the rubber under a tread element loses energy where the road
/// element's stones indent it (issue 29; [`super::indentation_law`]). In the
/// request JSON it is the optional `indentation_loss_factor`: absent, the
/// seed's elastic contact spring.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(try_from = "IndentationFields", into = "IndentationFields")]
pub enum IndentationLoss {
    /// The seed's contact spring, elastic (MODEL.md 3.2).
    #[default]
    Elastic,
    /// The tread compound's constant loss factor η in the indentation, by
    /// Lee and Radok's correspondence ([`super::indentation_law::LeeRadok`]):
    /// the same compound as [`TreadLoss::ConstantLoss`], a sensitivity
    /// option since no tan δ curve of a tread compound could be cited.
    ConstantLoss { loss_factor: f64 },
}

/// [`IndentationLoss`] as the request writes it.
#[derive(Serialize, Deserialize)]
struct IndentationFields {
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "present_or_null"
    )]
    indentation_loss_factor: Option<Option<f64>>,
}

impl From<IndentationLoss> for IndentationFields {
    fn from(loss: IndentationLoss) -> Self {
        IndentationFields {
            indentation_loss_factor: match loss {
                IndentationLoss::Elastic => None,
                IndentationLoss::ConstantLoss { loss_factor } => Some(Some(loss_factor)),
            },
        }
    }
}

impl TryFrom<IndentationFields> for IndentationLoss {
    type Error = String;
    fn try_from(f: IndentationFields) -> Result<Self, String> {
        match f.indentation_loss_factor {
            Some(None) => Err(
                "run.tread.indentation_loss_factor must be a number, not null (leave it out for the elastic contact spring)"
                    .into(),
            ),
            Some(Some(loss_factor)) => Ok(IndentationLoss::ConstantLoss { loss_factor }),
            None => Ok(IndentationLoss::Elastic),
        }
    }
}

/// Tread parameters, seed table 3.1 unless stated.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TreadParams {
    /// Block length along the circumference, m: 15 mm.
    pub block_length_m: f64,
    /// Block width, m: 20 mm (one contact column).
    pub block_width_m: f64,
    /// Block height (tread depth), m: 6 mm.
    pub block_height_m: f64,
    /// Spring-dampers per block: 7. Sets the element length δx = l/N.
    pub elements_per_block: usize,
    /// Void (groove) between blocks, in elements. The seed models voids as
    /// zero-stiffness elements without giving their length; 2 elements
    /// (4.3 mm) is our choice, a typical lateral groove of a passenger tread.
    /// 0 gives a slick tread.
    pub void_elements: usize,
    /// Element spring stiffness k_l, N/m: 1.5e5 (table 3.1; table B.2 lists
    /// 1.5e4). Consistent with E = 20 MPa: E·δx·w/h = 1.43e5.
    pub stiffness_n_per_m: f64,
    /// The element's loss law: the seed's damper d = 5 N·s/m by default.
    #[serde(flatten)]
    pub loss: TreadLoss,
    /// Shear modulus of the tread rubber for the contact law, Pa: 0.6 MPa
    /// (table B.2).
    pub shear_modulus_pa: f64,
    /// The local indentation's loss law: the seed's elastic spring by default.
    #[serde(flatten)]
    pub indentation: IndentationLoss,
    /// Lateral offset of the pattern between neighbouring columns, in
    /// elements (0: grooves straight across the tread).
    pub column_stagger_elements: usize,
    /// The central columns that run without grooves: a centre rib, as most
    /// passenger treads have, the blocks outside it (issue 13, the block
    /// pattern across). An even number, counted across the centre line of
    /// the (even) columns, so that the pattern stays symmetric: 2 makes the
    /// two middle columns a rib. 0: blocks across the whole tread.
    pub rib_columns: usize,
}

impl Default for TreadParams {
    fn default() -> Self {
        TreadParams {
            block_length_m: 0.015,
            block_width_m: 0.02,
            block_height_m: 0.006,
            elements_per_block: 7,
            void_elements: 2,
            stiffness_n_per_m: 1.5e5,
            loss: TreadLoss::default(),
            shear_modulus_pa: 0.6e6,
            indentation: IndentationLoss::Elastic,
            column_stagger_elements: 0,
            rib_columns: 0,
        }
    }
}

impl TreadParams {
    pub fn validate(&self) -> Result<(), Error> {
        request::check("run.tread.block_length_m", self.block_length_m)?;
        request::check("run.tread.block_width_m", self.block_width_m)?;
        request::check("run.tread.block_height_m", self.block_height_m)?;
        request::check("run.tread.elements_per_block", self.elements_per_block as f64)?;
        request::check("run.tread.void_elements", self.void_elements as f64)?;
        request::check("run.tread.stiffness_n_per_m", self.stiffness_n_per_m)?;
        match self.loss {
            TreadLoss::Damper { damping_ns_per_m } => request::check("run.tread.damping_ns_per_m", damping_ns_per_m)?,
            TreadLoss::ConstantLoss { loss_factor } => request::check("run.tread.loss_factor", loss_factor)?,
        };
        request::check("run.tread.shear_modulus_pa", self.shear_modulus_pa)?;
        if let IndentationLoss::ConstantLoss { loss_factor } = self.indentation {
            request::check("run.tread.indentation_loss_factor", loss_factor)?;
        }
        request::check("run.tread.column_stagger_elements", self.column_stagger_elements as f64)?;
        // Even (the table's `even`): the rib lies symmetric about the tread's centre line.
        request::check("run.tread.rib_columns", self.rib_columns as f64)?;
        Ok(())
    }

    /// The damper d, N·s/m, of a spring-damper tread; None for a loss factor.
    pub fn damping_ns_per_m(&self) -> Option<f64> {
        match self.loss {
            TreadLoss::Damper { damping_ns_per_m } => Some(damping_ns_per_m),
            TreadLoss::ConstantLoss { .. } => None,
        }
    }

    /// The loss factor η of a viscoelastic tread; None for the seed's damper.
    pub fn loss_factor(&self) -> Option<f64> {
        match self.loss {
            TreadLoss::ConstantLoss { loss_factor } => Some(loss_factor),
            TreadLoss::Damper { .. } => None,
        }
    }

    /// The same tread with a viscoelastic loss factor η in place of its damper.
    pub fn with_loss_factor(self, loss_factor: f64) -> TreadParams {
        TreadParams {
            loss: TreadLoss::ConstantLoss { loss_factor },
            ..self
        }
    }

    /// The element's law over steps of `dt_s` ([`super::tread_law`]): the
    /// Kelvin chain where a loss factor is given, else the seed's
    /// spring-damper. The chain is fitted to the element's own k, so a
    /// refined grid's scaled k scales every compliance of the chain and
    /// keeps its retardation times. The fit is the costly part: build the
    /// law once per run and hand it to each stepper of the run.
    pub fn law(&self, dt_s: f64) -> std::sync::Arc<dyn super::tread_law::TreadLaw> {
        match self.loss {
            TreadLoss::ConstantLoss { loss_factor } => std::sync::Arc::new(super::tread_law::KelvinChainLaw::new(
                &super::viscoelastic::KelvinChain::constant_loss(self.stiffness_n_per_m, loss_factor),
                dt_s,
            )),
            TreadLoss::Damper { damping_ns_per_m } => std::sync::Arc::new(super::tread_law::SpringDamper::new(
                self.stiffness_n_per_m,
                damping_ns_per_m,
                dt_s,
            )),
        }
    }

    /// The local indentation's law over steps of `dt_s`
    /// ([`super::indentation_law`]).
    pub fn indentation_law(&self, dt_s: f64) -> std::sync::Arc<dyn super::indentation_law::IndentationLaw> {
        match self.indentation {
            IndentationLoss::Elastic => std::sync::Arc::new(super::indentation_law::Elastic),
            IndentationLoss::ConstantLoss { loss_factor } => {
                std::sync::Arc::new(super::indentation_law::LeeRadok::constant_loss(loss_factor, dt_s))
            }
        }
    }

    /// The loss law with its damper d mapped by `scale` (a damper's d
    /// scales with the element's size as its k does; a loss factor does not).
    fn loss_scaled(&self, scale: impl Fn(f64) -> f64) -> TreadLoss {
        match self.loss {
            TreadLoss::Damper { damping_ns_per_m } => TreadLoss::Damper {
                damping_ns_per_m: scale(damping_ns_per_m),
            },
            other => other,
        }
    }

    /// Element length δx = block length / elements per block, m.
    pub fn element_length_m(&self) -> f64 {
        self.block_length_m / self.elements_per_block as f64
    }

    /// The same tread on a finer or coarser grid of `elements_per_block`
    /// elements a block: the voids keep their length in mm, and each
    /// element's stiffness and damping scale with its length, so the rubber
    /// stays the same (k_l = E δx w / h, seed section 3.3; a viscous layer's
    /// d = η δx w / h alike). Only so does a grid refinement converge to
    /// one tread instead of stiffening it.
    pub fn refined(&self, elements_per_block: usize) -> TreadParams {
        let old_dx = self.element_length_m();
        let mut t = TreadParams {
            elements_per_block,
            ..*self
        };
        let scale = t.element_length_m() / old_dx;
        t.void_elements = (self.void_elements as f64 * old_dx / t.element_length_m()).round() as usize;
        t.column_stagger_elements =
            (self.column_stagger_elements as f64 * old_dx / t.element_length_m()).round() as usize;
        t.stiffness_n_per_m *= scale;
        t.loss = self.loss_scaled(|d| d * scale);
        t
    }

    /// The tread on a finer lateral grid: each column split into
    /// `columns_per_column` narrower ones. As along the circumference
    /// ([`Self::refined`]), each element's stiffness and damping scale with
    /// its width (k_l = E δx w / h, seed section 3.3), so the rubber stays
    /// the same and the lateral refinement converges to one tread.
    pub fn split_across(&self, columns_per_column: usize) -> TreadParams {
        let m = columns_per_column.max(1) as f64;
        TreadParams {
            block_width_m: self.block_width_m / m,
            stiffness_n_per_m: self.stiffness_n_per_m / m,
            loss: self.loss_scaled(|d| d / m),
            // The rib keeps its width in mm.
            rib_columns: self.rib_columns * columns_per_column.max(1),
            ..*self
        }
    }

    /// Whether `column` of `columns` lies in the centre rib: its centre is
    /// within `rib_columns` / 2 column pitches of the tread's centre line.
    pub fn is_rib(&self, column: usize, columns: usize) -> bool {
        (2 * column as i64 + 1 - columns as i64).unsigned_abs() < self.rib_columns as u64
    }

    /// Pattern period in elements.
    pub fn period_elements(&self) -> usize {
        self.elements_per_block + self.void_elements
    }

    /// Whether tread element `material_index` (counted along the
    /// circumference) in `column` is rubber (true) or a void.
    pub fn is_solid(&self, material_index: i64, column: usize, columns: usize) -> bool {
        if self.is_rib(column, columns) {
            return true;
        }
        let p = self.period_elements() as i64;
        let shifted = material_index + (column * self.column_stagger_elements) as i64;
        shifted.rem_euclid(p) < self.elements_per_block as i64
    }
}
