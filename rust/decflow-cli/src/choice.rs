//! The kernels' named choices on the command line: [`Names`] lists a choice's names and
//! descriptions in `--help` (from the kernels' `named_choice!` lists, nothing written here), and
//! [`pick`] turns the value into the choice with the JS CLI's message (`cli/choices.mjs`).

use crate::io::CliError;
use clap::builder::{PossibleValue, TypedValueParser};
use decflow_kernels::core::NamedChoice;
use std::marker::PhantomData;

/// A clap value parser that keeps the text (so [`pick`] can refuse it with the JS CLI's message
/// and exit code) and shows the names of the choice `C` in the help.
pub struct Names<C>(PhantomData<C>);

impl<C> Names<C> {
    pub fn new() -> Self {
        Names(PhantomData)
    }
}

impl<C> Default for Names<C> {
    fn default() -> Self {
        Names::new()
    }
}

impl<C> Clone for Names<C> {
    fn clone(&self) -> Self {
        Names(PhantomData)
    }
}

impl<C: NamedChoice + Send + Sync> TypedValueParser for Names<C> {
    type Value = String;

    fn parse_ref(
        &self,
        _cmd: &clap::Command,
        _arg: Option<&clap::Arg>,
        value: &std::ffi::OsStr,
    ) -> Result<String, clap::Error> {
        Ok(value.to_string_lossy().into_owned())
    }

    fn possible_values(&self) -> Option<Box<dyn Iterator<Item = PossibleValue> + '_>> {
        Some(Box::new(C::all().iter().map(|c| PossibleValue::new(c.name()).help(c.description()))))
    }
}

/// The choice named `value` (a name or an alias; the kernels' default when absent), or the JS
/// CLI's usage error naming the flag: `unknown --flag 'v' (use a, b, c)`, exit code 2.
pub fn pick<C: NamedChoice>(flag: &str, value: Option<&str>) -> Result<C, CliError> {
    match value {
        None => Ok(C::default_choice()),
        Some(v) => C::from_name(v).ok_or_else(|| {
            let names: Vec<&str> = C::all().iter().map(|c| c.name()).collect();
            CliError::usage(format!("unknown {flag} '{v}' (use {})", names.join(", ")))
        }),
    }
}
