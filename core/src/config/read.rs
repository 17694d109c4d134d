//! Reading JSON objects with serde-json-core so that every error names its field.
//!
//! serde-json-core's own errors name no field, read a `null` into an `f64` as NaN, and have no
//! `deserialize_any`. So each input object is a raw struct of `Option`s that implements
//! [`JsonObject`]: its keys are matched by hand, the reader records the path of the value it is
//! reading in a [`ReadContext`] before it reads it, and an unknown key stops the read with its
//! name kept. A `null` reads as "absent" (the default applies). Range checks come after, in the
//! step that turns a raw struct into checked parameters.

use core::marker::PhantomData;

use serde::de::{self, DeserializeSeed, Deserializer, MapAccess, Visitor};
use serde::Deserialize;

use crate::error::{Error, FieldName};

/// What the reader was doing when it stopped: the path of the value being read, and the name of
/// an unknown key if that is why.
#[derive(Debug, Default)]
pub struct ReadContext {
    /// Path of the value being read (`vehicle.mass_kg`); `""` before the first key.
    pub field: &'static str,
    /// Set when a key is not a field of its object: the object's path and the key.
    pub unknown: Option<(&'static str, FieldName)>,
}

/// A raw input object: a struct of `Option`s whose fields are read by key.
pub trait JsonObject<'de>: Default {
    /// The object's path in the input (`"vehicle"`, `"median"`; `""` for the top level).
    const SCOPE: &'static str;

    /// Reads the value of `key` into `self`. Returns `Ok(false)`, having read nothing, when
    /// `key` is not a field of this object.
    fn read_field<A: MapAccess<'de>>(
        &mut self,
        key: &str,
        map: &mut A,
        ctx: &mut ReadContext,
    ) -> Result<bool, A::Error>;
}

/// Reads one plain value (number, string, bool, array) at `path`; `null` reads as `None`.
pub fn value<'de, A: MapAccess<'de>, T: Deserialize<'de>>(
    map: &mut A,
    ctx: &mut ReadContext,
    path: &'static str,
) -> Result<Option<T>, A::Error> {
    ctx.field = path;
    map.next_value::<Option<T>>()
}

/// Reads a nested object at its own scope.
pub fn object<'de, A: MapAccess<'de>, T: JsonObject<'de>>(
    map: &mut A,
    ctx: &mut ReadContext,
) -> Result<Option<T>, A::Error> {
    ctx.field = T::SCOPE;
    map.next_value_seed(OptionalObject::<T> {
        ctx,
        marker: PhantomData,
    })
}

struct OptionalObject<'c, T> {
    ctx: &'c mut ReadContext,
    marker: PhantomData<T>,
}

impl<'de, T: JsonObject<'de>> DeserializeSeed<'de> for OptionalObject<'_, T> {
    type Value = Option<T>;
    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<Option<T>, D::Error> {
        deserializer.deserialize_option(self)
    }
}

impl<'de, T: JsonObject<'de>> Visitor<'de> for OptionalObject<'_, T> {
    type Value = Option<T>;
    fn expecting(&self, f: &mut core::fmt::Formatter) -> core::fmt::Result {
        f.write_str("an object or null")
    }
    fn visit_none<E: de::Error>(self) -> Result<Option<T>, E> {
        Ok(None)
    }
    fn visit_some<D: Deserializer<'de>>(self, deserializer: D) -> Result<Option<T>, D::Error> {
        ObjectSeed::<T> {
            ctx: self.ctx,
            marker: PhantomData,
        }
        .deserialize(deserializer)
        .map(Some)
    }
}

struct ObjectSeed<'c, T> {
    ctx: &'c mut ReadContext,
    marker: PhantomData<T>,
}

impl<'de, T: JsonObject<'de>> DeserializeSeed<'de> for ObjectSeed<'_, T> {
    type Value = T;
    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<T, D::Error> {
        deserializer.deserialize_map(self)
    }
}

impl<'de, T: JsonObject<'de>> Visitor<'de> for ObjectSeed<'_, T> {
    type Value = T;
    fn expecting(&self, f: &mut core::fmt::Formatter) -> core::fmt::Result {
        f.write_str("an object")
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<T, A::Error> {
        let mut out = T::default();
        loop {
            self.ctx.field = T::SCOPE;
            let Some(key) = map.next_key::<&'de str>()? else {
                break;
            };
            if !out.read_field(key, &mut map, self.ctx)? {
                self.ctx.unknown = Some((T::SCOPE, FieldName::new(key)));
                return Err(de::Error::custom("unknown field"));
            }
        }
        Ok(out)
    }
}

/// Reads one JSON object of type `T` from `bytes` (trailing whitespace allowed).
pub fn parse<'de, T: JsonObject<'de>>(bytes: &'de [u8]) -> Result<T, Error> {
    let mut ctx = ReadContext::default();
    let mut de = serde_json_core::de::Deserializer::new(bytes, None);
    let seed = ObjectSeed::<T> {
        ctx: &mut ctx,
        marker: PhantomData,
    };
    match seed.deserialize(&mut de) {
        Ok(v) => match de.end() {
            Ok(_) => Ok(v),
            Err(e) => Err(Error::Json {
                field: "",
                reason: json_reason(&e),
            }),
        },
        Err(e) => Err(match ctx.unknown {
            Some((scope, name)) => Error::UnknownField { scope, name },
            None => Error::Json {
                field: ctx.field,
                reason: json_reason(&e),
            },
        }),
    }
}

/// A short, static description of a serde-json-core error.
fn json_reason(e: &serde_json_core::de::Error) -> &'static str {
    use serde_json_core::de::Error as E;
    match e {
        E::InvalidType => "wrong type (a number, string, bool, array or object was expected)",
        E::InvalidNumber => "not a valid number",
        E::EofWhileParsingList
        | E::EofWhileParsingObject
        | E::EofWhileParsingString
        | E::EofWhileParsingNumber
        | E::EofWhileParsingValue => "unexpected end of input",
        E::ExpectedColon => "expected ':'",
        E::ExpectedListCommaOrEnd => "expected ',' or ']'",
        E::ExpectedObjectCommaOrEnd => "expected ',' or '}'",
        E::ExpectedSomeIdent => "expected true, false or null",
        E::ExpectedSomeValue => "expected a value",
        E::KeyMustBeAString => "object key is not a string",
        E::TrailingCharacters => "trailing characters after the object",
        E::TrailingComma => "trailing comma",
        E::InvalidEscapeSequence | E::EscapedStringIsTooLong => {
            "escaped strings are not accepted in names"
        }
        _ => "malformed JSON",
    }
}

/// Implements [`JsonObject`] for a flat raw object whose JSON keys are its field names, each read
/// with [`value`] at the path `<scope>.<key>`: `flat_json_object!(RawSolver, "solver", [dt_s,
/// max_time_s]);`, or `flat_json_object!(RawControls<'de>, "controls", [steering]);` for an
/// object that borrows from the input.
macro_rules! flat_json_object {
    ($name:ident < 'de >, $scope:literal, [$($field:ident),+ $(,)?]) => {
        impl<'de> $crate::config::read::JsonObject<'de> for $name<'de> {
            const SCOPE: &'static str = $scope;
            flat_json_object!(@read $scope, [$($field),+]);
        }
    };
    ($name:ident, $scope:literal, [$($field:ident),+ $(,)?]) => {
        impl<'de> $crate::config::read::JsonObject<'de> for $name {
            const SCOPE: &'static str = $scope;
            flat_json_object!(@read $scope, [$($field),+]);
        }
    };
    (@read $scope:literal, [$($field:ident),+]) => {
        fn read_field<A: serde::de::MapAccess<'de>>(
            &mut self,
            key: &str,
            map: &mut A,
            ctx: &mut $crate::config::read::ReadContext,
        ) -> Result<bool, A::Error> {
            match key {
                $(
                    stringify!($field) => {
                        self.$field = $crate::config::read::value(
                            map,
                            ctx,
                            concat!($scope, ".", stringify!($field)),
                        )?
                    }
                )+
                _ => return Ok(false),
            }
            Ok(true)
        }
    };
}
pub(crate) use flat_json_object;
