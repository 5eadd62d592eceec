//! What the plotting commands (`lobe`, `albedo`) share: the white
//! material's coefficients as flags, the list of models, the plot size.

use clap::error::ErrorKind;
use clap::{value_parser, Arg, ArgAction, ArgMatches, Args, Command, FromArgMatches};
use lightlab::lighting::params::ParamValue;
use lightlab::lighting::{Param, ParamKind};
use lightlab::lobe::{check_plot_size, LobeParams};
use lightlab::scene::{LightingModel, Material};

use super::common::{parse_lighting, parse_size};
use super::size;

/// The parameter lobe plots compare several values of (`--alpha 10,100`).
const SEVERAL: Param = Param::Alpha;

/// The coefficients of the white material a plot is made with
/// (docs/MODELS.md#parameters), one flag per number and integer parameter
/// of [`Param::ALL`] (`--minnaert-k` for `minnaert_k`); each model reads
/// the ones it uses. The colours are white, and `ka` is `lobe`'s own flag
/// (albedo is measured with ka = 0).
#[derive(Debug, Clone)]
pub struct MaterialFlags {
    /// The white material with the coefficients given (and kd `None`
    /// when left out: each model's own default), alpha the first given.
    pub material: Material,
    /// Every alpha given.
    pub alpha: Vec<u32>,
    /// The parameters given on the command line (not left at their
    /// defaults), in [`Param::ALL`]'s order.
    pub given: Vec<Param>,
}

/// The flag of parameter `p`; `None` for the parameters that are not flags.
fn flag(p: Param) -> Option<Arg> {
    let spec = p.spec();
    let mut name = spec.name.chars();
    let mut help = match name.next() {
        Some(first) => format!("{}{}", first.to_uppercase(), name.as_str()),
        None => String::new(),
    };
    help += &format!(" ({}..={}): {}", spec.min, spec.max, spec.doc);
    let arg = Arg::new(spec.key)
        .long(spec.key.replace('_', "-"))
        .value_name(spec.key.to_uppercase())
        .action(ArgAction::Set);
    let arg = match spec.kind {
        ParamKind::Colour => return None,
        ParamKind::Number if p == Param::Ka => return None,
        ParamKind::Number => arg
            .value_parser(value_parser!(f32))
            .allow_negative_numbers(true),
        ParamKind::Integer => arg.value_parser(value_parser!(u32)),
    };
    let arg = match Material::default().get(p) {
        Some(v) => arg.default_value(text(v)),
        None => {
            help += "; each model's own default when left out";
            arg
        }
    };
    Some(if p == SEVERAL {
        help += "; lobe plots take several, comma-separated (10,100)";
        arg.action(ArgAction::Append)
            .value_delimiter(',')
            .help(help)
    } else {
        arg.help(help)
    })
}

/// A default as the command line writes it.
fn text(v: ParamValue) -> String {
    match v {
        ParamValue::Number(x) => x.to_string(),
        ParamValue::Integer(n) => n.to_string(),
        ParamValue::Colour(c) => format!("{},{},{}", c[0], c[1], c[2]),
    }
}

/// The parameter a matched argument sets, and its values.
fn values(m: &ArgMatches, p: Param) -> Result<Vec<ParamValue>, clap::Error> {
    let fail = |e: clap::parser::MatchesError| clap::Error::raw(ErrorKind::InvalidValue, e);
    let key = p.key();
    Ok(match p.spec().kind {
        ParamKind::Number => m
            .try_get_many::<f32>(key)
            .map_err(fail)?
            .into_iter()
            .flatten()
            .map(|&x| ParamValue::Number(x))
            .collect(),
        ParamKind::Integer => m
            .try_get_many::<u32>(key)
            .map_err(fail)?
            .into_iter()
            .flatten()
            .map(|&n| ParamValue::Integer(n))
            .collect(),
        ParamKind::Colour => Vec::new(),
    })
}

impl FromArgMatches for MaterialFlags {
    fn from_arg_matches(m: &ArgMatches) -> Result<Self, clap::Error> {
        let mut flags = MaterialFlags {
            material: LobeParams::default().material(),
            alpha: Vec::new(),
            given: Vec::new(),
        };
        flags.update_from_arg_matches(m)?;
        Ok(flags)
    }

    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> Result<(), clap::Error> {
        for p in Param::ALL.into_iter().filter(|&p| flag(p).is_some()) {
            let given = values(m, p)?;
            if let Some(&first) = given.first() {
                self.material.set(p, first);
            }
            let typed = m.value_source(p.key()) == Some(clap::parser::ValueSource::CommandLine);
            if typed && !self.given.contains(&p) {
                self.given.push(p);
            }
            if p == SEVERAL {
                self.alpha = given
                    .iter()
                    .filter_map(|v| match v {
                        ParamValue::Integer(n) => Some(*n),
                        ParamValue::Number(_) | ParamValue::Colour(_) => None,
                    })
                    .collect();
            }
        }
        Ok(())
    }
}

impl Args for MaterialFlags {
    fn augment_args(cmd: Command) -> Command {
        Param::ALL
            .into_iter()
            .filter_map(flag)
            .fold(cmd, |cmd, arg| cmd.arg(arg))
    }

    fn augment_args_for_update(cmd: Command) -> Command {
        MaterialFlags::augment_args(cmd)
    }
}

impl MaterialFlags {
    /// The plot parameters with these coefficients (and the first alpha).
    pub fn params(&self, incidence: f32, ka: f32) -> LobeParams {
        LobeParams {
            incidence,
            ..LobeParams::of_material(&self.material)
        }
        .with(Param::Ka, ParamValue::Number(ka))
    }
    /// The one alpha of a command that plots one per model; more than one
    /// is refused (INVALID_OPTION).
    pub fn single_alpha(&self) -> Result<(), lightlab::Error> {
        if self.alpha.len() > 1 {
            return Err(lightlab::Error::one(
                lightlab::Problem::new(
                    lightlab::ErrorCode::InvalidOption,
                    "this command takes one alpha; lobe plots compare several",
                )
                .field("--alpha")
                .value(
                    self.alpha
                        .iter()
                        .map(u32::to_string)
                        .collect::<Vec<_>>()
                        .join(","),
                ),
            ));
        }
        Ok(())
    }
}

impl MaterialFlags {
    /// Refuses a parameter given on the command line that none of `models`
    /// reads (INVALID_OPTION: `lobe --lighting ggx --alpha 10,100` would
    /// draw GGX once and ignore the flag), naming the models that do read it.
    pub fn read_by(&self, models: &[LightingModel]) -> Result<(), lightlab::Error> {
        let unread = self
            .given
            .iter()
            .find(|&&p| !models.iter().any(|m| m.descriptor().reads(p)));
        let Some(&p) = unread else {
            return Ok(());
        };
        let names = |ms: &mut dyn Iterator<Item = &LightingModel>| {
            ms.map(|m| m.descriptor().name)
                .collect::<Vec<_>>()
                .join(", ")
        };
        let readers = names(
            &mut LightingModel::ALL
                .iter()
                .filter(|m| m.descriptor().reads(p)),
        );
        let flag = format!("--{}", p.key().replace('_', "-"));
        let value = values_text(self, p).unwrap_or_default();
        Err(lightlab::Error::one(
            lightlab::Problem::new(
                lightlab::ErrorCode::InvalidOption,
                format!(
                    "none of the models plotted ({}) reads {}; the models that do: {} \
                     (docs/MODELS.md#parameters)",
                    names(&mut models.iter()),
                    p.key(),
                    readers
                ),
            )
            .field(flag)
            .value(value),
        ))
    }
}

/// The value(s) of given parameter `p` as the command line wrote them.
fn values_text(flags: &MaterialFlags, p: Param) -> Option<String> {
    if p == SEVERAL {
        let all: Vec<String> = flags.alpha.iter().map(u32::to_string).collect();
        return Some(all.join(","));
    }
    flags.material.get(p).map(text)
}

/// The models named by `--lighting` (repeated or comma-separated), each
/// once, in the order given; every model when none is named.
pub fn models(names: &[String]) -> Result<Vec<LightingModel>, lightlab::Error> {
    if names.is_empty() {
        return Ok(LightingModel::ALL.to_vec());
    }
    let mut out = Vec::new();
    for name in names {
        let m = parse_lighting(name)?;
        if !out.contains(&m) {
            out.push(m);
        }
    }
    Ok(out)
}

/// The plot size: `--size` checked for a plot.
pub fn plot_size(text: &str) -> Result<(u32, u32), lightlab::Error> {
    let (w, h) = parse_size(text)?;
    check_plot_size(w, h).map_err(|e| size::on_flag(e, text))?;
    Ok((w, h))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(args: &[&str]) -> MaterialFlags {
        let cmd = MaterialFlags::augment_args(Command::new("plot"));
        let m = cmd.try_get_matches_from(args).unwrap();
        MaterialFlags::from_arg_matches(&m).unwrap()
    }

    #[test]
    fn one_flag_per_coefficient() {
        let cmd = MaterialFlags::augment_args(Command::new("plot"));
        let longs: Vec<&str> = cmd.get_arguments().filter_map(|a| a.get_long()).collect();
        assert_eq!(
            longs,
            ["kd", "ks", "alpha", "roughness", "minnaert-k", "bands"]
        );
    }

    #[test]
    fn the_flags_set_the_white_material() {
        let f = parse(&["plot"]);
        assert_eq!(f.material, LobeParams::default().material());
        assert_eq!(f.material.kd, None);
        assert_eq!(f.alpha, [10]);
        let f = parse(&[
            "plot",
            "--kd",
            "0.7",
            "--ks",
            "-0.25",
            "--alpha",
            "20,200",
            "--roughness",
            "0.3",
            "--minnaert-k",
            "1.5",
            "--bands",
            "4",
        ]);
        let m = f.material;
        assert_eq!(
            (m.kd, m.ks, m.alpha, m.roughness, m.minnaert_k, m.bands),
            (Some(0.7), -0.25, 20, 0.3, 1.5, 4)
        );
        assert_eq!(f.alpha, [20, 200]);
        assert_eq!(
            parse(&["plot", "--alpha", "3", "--alpha", "4"]).alpha,
            [3, 4]
        );
    }
}
