//! The contact model's flags, built from the parameter table
//! ([`texroll::request`]): every command that runs the model flattens
//! [`ModelArgs`], so each grid, tread and run parameter is a flag of each
//! with the table's name, unit, range and default in its help; every
//! command that builds a tyre flattens [`TyreArgs`] (in
//! [`crate::operating::BeltArgs`]), the tyre's construction. Speed and
//! load ([`crate::operating::OperatingArgs`]), the belt's law
//! ([`crate::operating::BeltArgs`]) and the texture's filter
//! ([`crate::read_args::RoadArgs`]) keep their own shared groups.

use std::marker::PhantomData;

use clap::{Arg, ArgAction, ArgMatches, Args, Command, FromArgMatches};
use texroll::request::{Group, Parameter, PARAMETERS};
use texroll::RrcRequest;

/// Which of the table's groups a set of flags carries.
pub trait Carries: Clone + std::fmt::Debug + Default + Send + Sync + 'static {
    fn carries(p: &Parameter) -> bool;
}

/// The grid, tread and run: the flags of every command that runs the model.
#[derive(Debug, Clone, Default)]
pub struct Model;
impl Carries for Model {
    fn carries(p: &Parameter) -> bool {
        matches!(p.group, Group::Grid | Group::Tread | Group::Run)
    }
}

/// The tyre's construction: the flags of every command that builds a tyre.
#[derive(Debug, Clone, Default)]
pub struct Construction;
impl Carries for Construction {
    fn carries(p: &Parameter) -> bool {
        p.group == Group::Tyre
    }
}

/// The table's parameters of the groups `C` carries given on the command
/// line, each with its value in the field's unit.
#[derive(Debug, Clone, Default)]
pub struct TableArgs<C: Carries> {
    pub values: Vec<(&'static Parameter, f64)>,
    carries: PhantomData<C>,
}

pub type ModelArgs = TableArgs<Model>;
pub type TyreArgs = TableArgs<Construction>;

impl<C: Carries> TableArgs<C> {
    /// The parameters this group carries.
    pub fn carries(p: &Parameter) -> bool {
        C::carries(p)
    }

    /// `request` with the given parameters set.
    pub fn apply(&self, request: &RrcRequest) -> Result<RrcRequest, String> {
        request.with_parameters(&self.values).map_err(|e| e.to_string())
    }

    /// The value given for a flag, in the field's unit.
    pub fn get(&self, flag: &str) -> Option<f64> {
        self.values.iter().find(|(p, _)| p.flag == flag).map(|&(_, v)| v)
    }
}

fn help(p: &Parameter) -> String {
    let in_flag = |v: f64| format!("{}", v / p.scale);
    let unit = if p.flag_unit == "-" {
        String::new()
    } else {
        format!(" {}", p.flag_unit)
    };
    let default = p
        .default
        .map_or("unset".to_string(), |d| format!("{}{unit}", in_flag(d)));
    format!(
        "{} [{} to {}{unit}; default {default}: {}]",
        p.help,
        in_flag(p.min),
        in_flag(p.max),
        p.source
    )
}

impl<C: Carries> Args for TableArgs<C> {
    fn augment_args(cmd: Command) -> Command {
        PARAMETERS.iter().filter(|p| Self::carries(p)).fold(cmd, |cmd, p| {
            let mut arg = Arg::new(p.flag)
                .long(p.flag)
                .value_name(if p.integer { "N" } else { "VALUE" })
                .help(help(p))
                .value_parser(clap::value_parser!(f64))
                .action(ArgAction::Set)
                .allow_negative_numbers(true);
            if !p.excludes.is_empty() {
                arg = arg.conflicts_with(p.excludes);
            }
            cmd.arg(arg)
        })
    }
    fn augment_args_for_update(cmd: Command) -> Command {
        Self::augment_args(cmd)
    }
}

impl<C: Carries> FromArgMatches for TableArgs<C> {
    fn from_arg_matches(matches: &ArgMatches) -> Result<Self, clap::Error> {
        let values = PARAMETERS
            .iter()
            .filter(|p| Self::carries(p))
            .filter_map(|p| matches.get_one::<f64>(p.flag).map(|&v| (p, p.field_value(v))))
            .collect();
        Ok(TableArgs {
            values,
            carries: PhantomData,
        })
    }
    fn update_from_arg_matches(&mut self, matches: &ArgMatches) -> Result<(), clap::Error> {
        *self = Self::from_arg_matches(matches)?;
        Ok(())
    }
}
