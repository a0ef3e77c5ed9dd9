//! The table itself: one row per parameter (see the module above for the
//! columns). Defaults are those of the request types' `Default`, and a test
//! (tests/parameters.rs) holds the two equal.

use super::{Apply, Group, Parameter};

/// A row that sets its field, with the flag in the field's unit.
const fn row(field: &'static str, flag: &'static str, group: Group) -> Parameter {
    Parameter {
        field,
        flag,
        group,
        label: "",
        unit: "-",
        flag_unit: "-",
        scale: 1.0,
        min: 0.0,
        max: 0.0,
        integer: false,
        even: false,
        default: None,
        source: "",
        help: "",
        apply: Apply::Field,
        excludes: "",
    }
}

const fn count(field: &'static str, flag: &'static str, group: Group) -> Parameter {
    Parameter {
        integer: true,
        ..row(field, flag, group)
    }
}

pub static PARAMETERS: &[Parameter] = &[
    // The operating point.
    Parameter {
        label: "speed",
        unit: "km/h",
        flag_unit: "km/h",
        min: 5.0,
        max: 200.0,
        default: Some(80.0),
        source: "seed section 3.4 (MODEL.md 3.4): the measurements' 80 km/h",
        help: "Vehicle speed.",
        ..row("tyre.operating_point.speed_kmh", "speed-kmh", Group::Operating)
    },
    Parameter {
        label: "wheel load",
        unit: "N",
        flag_unit: "N",
        min: 500.0,
        max: 10_000.0,
        default: Some(4100.0),
        source: "seed section 3.4 (MODEL.md 3.4): 4100 N per wheel",
        help: "Wheel load.",
        ..row("tyre.operating_point.load_n", "load-n", Group::Operating)
    },
    // The belt.
    Parameter {
        label: "inflation pressure",
        unit: "Pa",
        flag_unit: "kPa",
        scale: 1e3,
        min: 0.5e5,
        max: 5.0e5,
        default: Some(2.0e5),
        source: "seed: 2 bar (src/tyre/params.rs)",
        help: "Inflation pressure: it sets the belt's tensions (membrane T = pR) and the sidewalls' stiffness.",
        ..row("tyre.tyre.inflation_pa", "inflation-kpa", Group::Belt)
    },
    Parameter {
        label: "belt damping α",
        unit: "1/s",
        flag_unit: "1/s",
        min: 0.0,
        max: 5000.0,
        default: Some(500.0),
        source: "seed eq. 3.5: α = 500 1/s (its table B.2 lists 300)",
        help: "The belt's mass-proportional (Rayleigh) damping α: a mode of ω is damped at ζ = α / (2ω).",
        ..row("tyre.tyre.damping_alpha_per_s", "belt-alpha-per-s", Group::Belt)
    },
    Parameter {
        label: "belt damping ratio ζ",
        min: 0.002,
        max: 0.5,
        source: "a sensitivity option: no measured ζ of a passenger tyre is cited (docs/validation.md)",
        help: "A modal damping ratio ζ for every belt mode, in place of α: mode (n, q) is damped by 2ζω₀.",
        excludes: "belt-alpha-per-s",
        ..row("tyre.tyre.damping_ratio", "belt-damping-ratio", Group::Belt)
    },
    // The tyre's construction (a property file sets some: src/tyre/fitted.rs, FILE_SETS).
    Parameter {
        label: "rolling radius",
        unit: "m",
        flag_unit: "mm",
        scale: 1e-3,
        min: 0.15,
        max: 0.6,
        default: Some(0.316),
        source: "seed section 3.4 (MODEL.md 3.4): 0.316 m",
        help: "The tyre's rolling radius.",
        ..row("tyre.tyre.radius_m", "radius-mm", Group::Tyre)
    },
    Parameter {
        label: "belt width",
        unit: "m",
        flag_unit: "mm",
        scale: 1e-3,
        min: 0.08,
        max: 0.4,
        default: Some(0.18),
        source: "a 225-section tyre: the tread about 0.8 of the section width (src/tyre/params.rs)",
        help: "Width of the belt between its supported edges; the contact columns must fit inside it.",
        ..row("tyre.tyre.belt_width_m", "belt-width-mm", Group::Tyre)
    },
    Parameter {
        label: "belt areal mass",
        unit: "kg/m²",
        flag_unit: "kg/m²",
        min: 2.0,
        max: 60.0,
        default: Some(13.0),
        source: "our estimate: 9 mm of tread rubber at 1150 kg/m³ and two steel plies and a cap ply (src/tyre/params.rs)",
        help: "Mass per unit area of belt and tread (the plate belts; the ring has its own).",
        ..row("tyre.tyre.areal_mass_kg_per_m2", "areal-mass-kg-per-m2", Group::Tyre)
    },
    Parameter {
        label: "radius of the widest section",
        unit: "m",
        flag_unit: "mm",
        scale: 1e-3,
        min: 0.05,
        max: 0.6,
        default: Some(0.277),
        source: "a 16-in rim (0.203 m) plus 55 % of the 135 mm section height of a 225/60 R16 (src/tyre/params.rs)",
        help: "Radius at which the sidewall bulges to the section width: it sets the lateral membrane tension. Below the rolling radius (at most 0.99 of it).",
        ..row("tyre.tyre.max_width_radius_m", "max-width-radius-mm", Group::Tyre)
    },
    Parameter {
        label: "sidewall height",
        unit: "m",
        flag_unit: "mm",
        scale: 1e-3,
        min: 0.03,
        max: 0.3,
        default: Some(0.1),
        source: "the 135 mm section height of a 225/60 R16 less the rim flange and the crown (src/tyre/params.rs)",
        help: "Radial height of one sidewall, from the rim flange's top to the belt edge.",
        ..row("tyre.tyre.sidewall_height_m", "sidewall-height-mm", Group::Tyre)
    },
    Parameter {
        label: "belt bending stiffness along the tyre",
        unit: "N·m",
        flag_unit: "N·m",
        min: 0.01,
        max: 1000.0,
        default: Some(13.0),
        source: "our estimate: two steel-cord plies as a sandwich, 2·E·t·(d/2)² plus their own bending (src/tyre/params.rs)",
        help: "Circumferential bending stiffness of the belt per unit width.",
        ..row("tyre.tyre.bending_circ_nm", "bending-circ-nm", Group::Tyre)
    },
    Parameter {
        label: "belt bending stiffness across the tyre",
        unit: "N·m",
        flag_unit: "N·m",
        min: 0.01,
        max: 1000.0,
        default: Some(2.6),
        source: "our estimate: the same plies about five times softer across at ±22° (src/tyre/params.rs)",
        help: "Lateral bending stiffness of the belt per unit width.",
        ..row("tyre.tyre.bending_lat_nm", "bending-lat-nm", Group::Tyre)
    },
    Parameter {
        label: "section width",
        unit: "m",
        flag_unit: "mm",
        scale: 1e-3,
        min: 0.1,
        max: 0.5,
        default: Some(0.225),
        source: "the size designation of a 225/60 R16 (ETRTO)",
        help: "Section width of the tyre: the sidewalls bulge to it (used when the sidewalls carry the belt).",
        ..row("tyre.tyre.section_width_m", "section-width-mm", Group::Tyre)
    },
    Parameter {
        label: "rim radius",
        unit: "m",
        flag_unit: "mm",
        scale: 1e-3,
        min: 0.1,
        max: 0.6,
        default: Some(0.2032),
        source: "a 16-in rim: 16 in / 2",
        help: "Radius of the rim's bead seat, below the radius of the widest section (used when the sidewalls carry the belt).",
        ..row("tyre.tyre.rim_radius_m", "rim-radius-mm", Group::Tyre)
    },
    Parameter {
        label: "rim width",
        unit: "m",
        flag_unit: "mm",
        scale: 1e-3,
        min: 0.05,
        max: 0.5,
        default: Some(0.165),
        source: "6.5 in, the measuring rim of a 225/60 R16 (ETRTO)",
        help: "Width of the rim between its flanges, at most the section width (used when the sidewalls carry the belt).",
        ..row("tyre.tyre.rim_width_m", "rim-width-mm", Group::Tyre)
    },
    Parameter {
        label: "rim flange height",
        unit: "m",
        flag_unit: "mm",
        scale: 1e-3,
        min: 0.0,
        max: 0.05,
        default: Some(0.0175),
        source: "a J contour (ETRTO; ISO 4000-2)",
        help: "Height of the rim flange; the sidewall leaves the rim at its top (used when the sidewalls carry the belt).",
        ..row("tyre.tyre.rim_flange_height_m", "rim-flange-height-mm", Group::Tyre)
    },
    // The ring on its sidewalls (`--belt ring`; src/tyre/ring.rs).
    Parameter {
        label: "ring areal mass",
        unit: "kg/m²",
        flag_unit: "kg/m²",
        min: 2.0,
        max: 100.0,
        default: Some(23.829594116804962),
        source: "the TNO 205/60 R15 rigid ring per unit belt area (SOURCES.md §1, §3; RingParams::identify): BELT_MASS / (2πR b)",
        help: "Mass of the ring per unit belt area.",
        ..row("tyre.tyre.ring.areal_mass_kg_per_m2", "ring-areal-mass-kg-per-m2", Group::Tyre)
    },
    Parameter {
        label: "ring radial foundation",
        unit: "N/m³",
        flag_unit: "N/m³",
        min: 0.0,
        max: 1e9,
        default: Some(8259793.777926944),
        source: "the TNO 205/60 R15 rigid ring per unit belt area (SOURCES.md §1, §3; RingParams::identify): FREQ_LONG and FREQ_WINDUP",
        help: "The sidewalls' radial stiffness per unit belt area, at the reference pressure.",
        ..row("tyre.tyre.ring.radial_foundation_n_per_m3", "ring-radial-foundation-n-per-m3", Group::Tyre)
    },
    Parameter {
        label: "ring tangential foundation",
        unit: "N/m³",
        flag_unit: "N/m³",
        min: 1e4,
        max: 1e9,
        default: Some(2788724.2505359165),
        source: "the TNO 205/60 R15 rigid ring per unit belt area (SOURCES.md §1, §3; RingParams::identify): FREQ_WINDUP with BELT_IYY",
        help: "The sidewalls' tangential stiffness per unit belt area, at the reference pressure.",
        ..row("tyre.tyre.ring.tangential_foundation_n_per_m3", "ring-tangential-foundation-n-per-m3", Group::Tyre)
    },
    Parameter {
        label: "ring reference pressure",
        unit: "Pa",
        flag_unit: "kPa",
        scale: 1e3,
        min: 5e4,
        max: 5e5,
        default: Some(220000.0),
        source: "the TNO 205/60 R15 rigid ring per unit belt area (SOURCES.md §1, §3; RingParams::identify): NOMPRES",
        help: "The pressure the ring's foundations hold at; they scale with the inflation pressure over it.",
        ..row("tyre.tyre.ring.reference_pressure_pa", "ring-reference-pressure-kpa", Group::Tyre)
    },
    Parameter {
        label: "ring damping ratio",
        unit: "-",
        flag_unit: "-",
        min: 0.002,
        max: 0.5,
        default: Some(0.04881),
        source: "the TNO 205/60 R15 rigid ring per unit belt area (SOURCES.md §1, §3; RingParams::identify): DAMP_LONG; the same ζ assumed above 100 Hz, where no source was found",
        help: "Modal damping ratio ζ of every ring mode (`--belt-damping-ratio` replaces it).",
        ..row("tyre.tyre.ring.damping_ratio", "ring-damping-ratio", Group::Tyre)
    },
    Parameter {
        label: "ring membrane stiffness",
        unit: "N/m",
        flag_unit: "N/m",
        min: 1e5,
        max: 1e10,
        default: Some(2e7),
        source: "our estimate: two steel-cord plies 1 mm thick at about 10 GPa along the tyre (src/tyre/ring.rs)",
        help: "The belt's circumferential membrane stiffness E t, which only breathing (n = 0) strains.",
        ..row("tyre.tyre.ring.membrane_stiffness_n_per_m", "ring-membrane-stiffness-n-per-m", Group::Tyre)
    },
    // The contact grid.
    Parameter {
        label: "elements moved per step n_t",
        min: 1.0,
        max: 8.0,
        default: Some(1.0),
        source: "seed section 3.4 (MODEL.md 3.4): n_t = 1",
        help: "Road elements moved per time step, δt = n_t δx / v. Above 1 each element skips nodes and rough textures excite the belt more (docs/model.md, \"Time step and grid\").",
        ..count("tyre.grid.nt", "nt", Group::Grid)
    },
    Parameter {
        label: "contact margin",
        unit: "m",
        flag_unit: "mm",
        scale: 1e-3,
        min: 0.0,
        max: 0.1,
        default: Some(0.015),
        source: "texroll: a block length (docs/model.md, \"Grid margin\")",
        help: "Rows of contact nodes kept beyond the smooth-road patch at each end, at least; the grid grows further until the tread clears the profile's highest peak.",
        ..row("tyre.grid.contact_margin_m", "contact-margin-mm", Group::Grid)
    },
    Parameter {
        label: "lateral belt modes kept",
        min: 1.0,
        max: 200.0,
        default: Some(15.0),
        source: "convergence, `texroll tyre --convergence` (docs/model.md, \"Modes and record length, by convergence\")",
        help: "Lateral modes of the belt kept (cos(qπy/b), q < this), for convergence studies with finer lateral grids; the tyre is then built for it.",
        ..count("tyre.grid.max_lat_order", "max-lat-order", Group::Grid)
    },
    Parameter {
        label: "circumferential belt modes kept",
        unit: "-",
        flag_unit: "-",
        min: 1.0,
        max: 2000.0,
        default: Some(160.0),
        source: "convergence, `texroll tyre --convergence` (docs/model.md, \"Modes and record length, by convergence\")",
        help: "Highest circumferential order n of the belt modes kept (|n| ≤ this), for convergence studies; the tyre is then built for it.",
        ..count("tyre.grid.max_circ_order", "max-circ-order", Group::Grid)
    },
    Parameter {
        label: "contact columns",
        unit: "-",
        flag_unit: "-",
        min: 1.0,
        max: 32.0,
        default: Some(8.0),
        source: "seed table 3.1: 8 blocks of 20 mm, the 160 mm tread of a 225-section tyre",
        help: "Contact columns across the tread, placed symmetric about the centre line; they must fit inside the belt.",
        ..count("tyre.grid.columns", "columns", Group::Grid)
    },
    Parameter {
        label: "texture clearance",
        unit: "m",
        flag_unit: "mm",
        scale: 1e-3,
        min: 0.0,
        max: 0.03,
        default: Some(0.0),
        source: "texroll: 0, the run sets it from the profile's highest peak (docs/model.md, \"Grid margin\"; MAX_TEXTURE_CLEARANCE_M)",
        help: "Height the undeformed tread must clear the smooth road by beyond the grid, at least: the run raises it to the profile's highest peak.",
        ..row("tyre.grid.texture_clearance_m", "texture-clearance-mm", Group::Grid)
    },
    Parameter {
        label: "contact columns per block width",
        min: 1.0,
        max: 4.0,
        default: Some(1.0),
        source: "seed: one column of elements per 20 mm block width",
        help: "Splits each 20 mm contact column into 1, 2 or 4 narrower ones across the same tread, a finer lateral grid for convergence studies and area scans: each element's stiffness and damping scale with its width (an explicit tread stiffness or damping is then the narrow element's).",
        apply: Apply::SplitColumns,
        ..count("columns_per_column", "columns-per-column", Group::Grid)
    },
    // The tread.
    Parameter {
        label: "block length",
        unit: "m",
        flag_unit: "mm",
        scale: 1e-3,
        min: 2e-3,
        max: 0.1,
        default: Some(0.015),
        source: "seed section 3.2 (MODEL.md 3.2): 15 mm",
        help: "Length of a tread block along the circumference; with the elements per block it sets the element length δx.",
        ..row("run.tread.block_length_m", "block-length-mm", Group::Tread)
    },
    Parameter {
        label: "block width",
        unit: "m",
        flag_unit: "mm",
        scale: 1e-3,
        min: 2e-3,
        max: 0.1,
        default: Some(0.02),
        source: "seed section 3.2 (MODEL.md 3.2): 20 mm",
        help: "Width of a tread block across the tread: the contact column pitch.",
        ..row("run.tread.block_width_m", "block-width-mm", Group::Tread)
    },
    Parameter {
        label: "block height",
        unit: "m",
        flag_unit: "mm",
        scale: 1e-3,
        min: 1e-3,
        max: 0.02,
        default: Some(0.006),
        source: "seed section 3.2 (MODEL.md 3.2): 6 mm",
        help: "Height of the tread rubber layer h in the contact law (Yang 1998).",
        ..row("run.tread.block_height_m", "block-height-mm", Group::Tread)
    },
    Parameter {
        label: "elements per block",
        min: 1.0,
        max: 50.0,
        default: Some(7.0),
        source: "seed section 3.2 (MODEL.md 3.2): 7 spring-dampers per block",
        help: "Spring-dampers per tread block; sets the element length δx. A refined grid of the same tread: voids keep their length, and each element's stiffness and damping scale with δx (set them explicitly to override).",
        apply: Apply::RefineTread,
        ..count("run.tread.elements_per_block", "elements-per-block", Group::Tread)
    },
    Parameter {
        label: "void between blocks",
        min: 0.0,
        max: 50.0,
        default: Some(2.0),
        source: "texroll: 2 elements (4.3 mm) of groove between 15 mm blocks",
        help: "Void (groove) length between blocks, elements (0: slick).",
        ..count("run.tread.void_elements", "void-elements", Group::Tread)
    },
    Parameter {
        label: "column stagger",
        min: 0.0,
        max: 100.0,
        default: Some(0.0),
        source: "seed: grooves straight across",
        help: "Offset of the block pattern from one column to the next, elements (0: grooves straight across).",
        ..count("run.tread.column_stagger_elements", "column-stagger-elements", Group::Tread)
    },
    Parameter {
        label: "rib columns",
        min: 0.0,
        max: 64.0,
        default: Some(0.0),
        source: "seed: blocks across the whole tread",
        help: "Central columns that run as a rib, without grooves, in block widths: an even number (2: the two middle columns), as the rib lies symmetric about the tread's centre line, between its columns.",
        even: true,
        ..count("run.tread.rib_columns", "rib-columns", Group::Tread)
    },
    Parameter {
        label: "tread stiffness k_l",
        unit: "N/m",
        flag_unit: "N/m",
        min: 1e3,
        max: 1e8,
        default: Some(1.5e5),
        source: "seed section 3.2 (MODEL.md 3.2): k_l = 1.5e5 N/m (table B.2: 1.5e4)",
        help: "Tread element stiffness k_l.",
        ..row("run.tread.stiffness_n_per_m", "tread-stiffness-n-per-m", Group::Tread)
    },
    Parameter {
        label: "tread damping d",
        unit: "N s/m",
        flag_unit: "N s/m",
        min: 0.0,
        max: 1e4,
        default: Some(5.0),
        source: "seed section 3.2 (MODEL.md 3.2): d = 5 N s/m",
        help: "Tread element damping d of the spring-damper law (ignored by a viscoelastic tread: give one or the other).",
        ..row("run.tread.damping_ns_per_m", "tread-damping-ns-per-m", Group::Tread)
    },
    Parameter {
        label: "tread loss factor η",
        min: 0.02,
        max: 0.5,
        source: "a sensitivity option: no tan δ curve of a tread is cited (docs/model.md, \"The tread's loss law\")",
        help: "A viscoelastic tread of loss factor η in place of the damper: each element a Kelvin chain fitted to k(1 + iη) over 10 Hz-10 kHz, |k*| = k at 316 Hz.",
        excludes: "tread-damping-ns-per-m",
        ..row("run.tread.loss_factor", "tread-loss-factor", Group::Tread)
    },
    Parameter {
        label: "indentation loss factor η",
        min: 0.02,
        max: 0.5,
        source: "a sensitivity option, the tread's compound in the contact spring by Lee and Radok's correspondence (J. Appl. Mech. 27, 1960); no tan δ curve of a tread compound is cited (docs/model.md, \"The local indentation's loss\")",
        help: "The rubber under each tread element, indented by the road's stones, loses energy as a compound of loss factor η (a Kelvin chain over 10 Hz-10 kHz, |j*| = 1 at 316 Hz, in the contact spring's hereditary law). Left out: the seed's elastic contact spring.",
        ..row("run.tread.indentation_loss_factor", "indentation-loss-factor", Group::Tread)
    },
    Parameter {
        label: "rubber shear modulus G",
        unit: "Pa",
        flag_unit: "Pa",
        min: 1e4,
        max: 1e9,
        default: Some(0.6e6),
        source: "seed section 3.2 (MODEL.md 3.2): E = 20 MPa, G = 0.6 MPa",
        help: "Tread rubber shear modulus of the contact law.",
        ..row("run.tread.shear_modulus_pa", "shear-modulus-pa", Group::Tread)
    },
    // The run.
    Parameter {
        label: "smooth-road RRC",
        min: 0.0,
        max: 0.05,
        default: Some(0.008),
        source: "texroll: the seed's totals near 0.01 with the texture part up to 20 % of it (MODEL.md 3.4)",
        help: "Smooth-road part of the RRC, added to the texture part. With a tyre property file, the file's rolling-resistance moment takes its place unless this is given (CLI, Python; on the page, a value other than its default).",
        ..row("run.rrc_smooth", "rrc-smooth", Group::Run)
    },
    Parameter {
        label: "revolutions at most",
        min: 1.0,
        max: 50.0,
        default: Some(10.0),
        source: "seed section 3.4 (MODEL.md 3.4): 10 revolutions",
        help: "Upper limit of the simulated distance, revolutions.",
        ..row("run.max_revolutions", "max-revolutions", Group::Run)
    },
    Parameter {
        label: "load tolerance",
        min: 1e-4,
        max: 0.1,
        default: Some(0.005),
        source: "texroll issue 4: 0.5 %",
        help: "The measured window's mean contact force must be within this fraction of the load.",
        ..row("run.load_tolerance", "load-tolerance", Group::Run)
    },
    Parameter {
        label: "equilibrium tolerance",
        unit: "m",
        flag_unit: "m",
        min: 1e-14,
        max: 1e-6,
        default: Some(1e-10),
        source: "texroll: 0.1 nm of indentation residual, far below the texture's micrometres",
        help: "Tolerance of each step's equilibrium on the indentation residual.",
        ..row("run.tolerance_m", "tolerance-m", Group::Run)
    },
    Parameter {
        label: "measured windows",
        min: 1.0,
        max: 10.0,
        default: Some(1.0),
        source: "seed: one revolution measured",
        help: "Consecutive windows measured once the load is controlled: RRC_texture is their mean, with its standard error; each meets the tread pattern at another phase (docs/model.md, \"Noise of one run\").",
        ..count("run.measured_windows", "windows", Group::Run)
    },
    Parameter {
        label: "segment length",
        unit: "m",
        flag_unit: "m",
        min: 1.0,
        max: 1000.0,
        default: Some(10.0),
        source: "the ERPUG network-survey unit of 10 m (docs/model.md, \"Along the road\")",
        help: "A profile longer than this is rolled along once, in segments of about this length; a shorter one is repeated.",
        ..row("run.segment_length_m", "segment-length-m", Group::Run)
    },
    Parameter {
        label: "force-map snapshots",
        min: 0.0,
        max: 200.0,
        default: Some(6.0),
        source: "texroll: six snapshots for the page's time slider",
        help: "Snapshots of the contact-force map spread over the measured window.",
        ..count("run.force_map_instants", "frames", Group::Run)
    },
    Parameter {
        label: "animation frames",
        min: 0.0,
        max: 400.0,
        default: Some(0.0),
        source: "texroll: none unless asked (src/rolling/clip.rs, MAX_CLIP_FRAMES)",
        help: "Frames of one tread block's passage through the patch, of consecutive steps where they fit (`histories.clip`).",
        ..count("run.animation_frames", "animation-frames", Group::Run)
    },
    // The texture before the run.
    Parameter {
        label: "unevenness cut-off",
        unit: "mm",
        flag_unit: "mm",
        min: 100.0,
        max: 10_000.0,
        default: Some(500.0),
        source: "ISO 13473-1: megatexture ends at 500 mm (docs/model.md, \"From profile to road texture\")",
        help: "Cut-off wavelength of the unevenness filter (zero-phase Butterworth, half the amplitude at the cut-off): longer waves are removed before the contact run.",
        ..row("unevenness_cutoff_mm", "unevenness-cutoff-mm", Group::Texture)
    },
    // A flexible road: set by road-fit's model file (`--road FIT.json`), not by a flag.
    Parameter {
        label: "shaker plate area",
        unit: "m²",
        flag_unit: "m²",
        min: 1e-7,
        max: 1.0,
        default: None,
        source: "unset: fitted by `texroll road-fit` to a shaker measurement (docs/model.md, \"Flexible road\")",
        help: "Loaded area of the plate the road was measured through: a layer's stiffness, damping and mass per area are the plate's over it.",
        ..row("run.flexible_road.plate_area_m2", "", Group::Road)
    },
    Parameter {
        label: "road stiffness",
        unit: "N/m",
        flag_unit: "N/m",
        min: 1e2,
        max: 1e18,
        default: None,
        source: "unset: fitted by `texroll road-fit` to a shaker measurement (docs/model.md, \"Flexible road\")",
        help: "Static stiffness of the fitted road model, as measured through the plate.",
        ..row("run.flexible_road.model.stiffness_n_per_m", "", Group::Road)
    },
    Parameter {
        label: "road damping",
        unit: "N·s/m",
        flag_unit: "N·s/m",
        min: 1e-3,
        max: 1e6,
        default: None,
        source: "unset: fitted by `texroll road-fit` to a shaker measurement (docs/model.md, \"Flexible road\")",
        help: "Damping of the fitted road model, as measured through the plate.",
        ..row("run.flexible_road.model.damping_ns_per_m", "", Group::Road)
    },
    Parameter {
        label: "plate and rig mass",
        unit: "kg",
        flag_unit: "kg",
        min: 0.0,
        max: 10.0,
        default: None,
        source: "unset: fitted by `texroll road-fit` to a shaker measurement (docs/model.md, \"Flexible road\")",
        help: "The moving mass of the rig and plate the fit found (the run drops it: the rig does not ride on the road under a tyre).",
        ..row("run.flexible_road.model.m1_kg", "", Group::Road)
    },
    Parameter {
        label: "road mass",
        unit: "kg",
        flag_unit: "kg",
        min: 1e-5,
        max: 10.0,
        default: None,
        source: "unset: fitted by `texroll road-fit` to a shaker measurement (docs/model.md, \"Flexible road\")",
        help: "The road's own moving mass of the two-mass model (checked for that model only).",
        ..row("run.flexible_road.model.m2_kg", "", Group::Road)
    },
];
