//! A `[[schedule]]` entry's `set = { c = 1.2, … }`: a small sorted list of (key, value).
//!
//! It was a `BTreeMap<String, f64>`, whose first node alone takes about 370 bytes: with
//! 100 000 schedule changes the parsed scenario was 9 times its text (issue 16: parsing stays
//! under 4× the input). A sorted `Vec` of boxed keys takes 24 bytes per key, and keeps what
//! the map gave: iteration in key order (the order of the schedule slots, hence of the
//! outputs), one value per key (the last given), and the same serde form and `Debug` text.

use serde::de::{MapAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// Parameter keys and their values, sorted by key, each key once.
#[derive(Clone, Default, PartialEq)]
pub struct SetList(Vec<(Box<str>, f64)>);

impl SetList {
    /// An empty list.
    pub fn new() -> Self {
        SetList(Vec::new())
    }

    /// Whether no key is set.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// How many keys are set.
    pub fn len(&self) -> usize {
        self.0.len()
    }

    /// Sets `key` to `value`, keeping the order; returns the value it replaces.
    pub fn insert(&mut self, key: &str, value: f64) -> Option<f64> {
        match self.0.binary_search_by(|(k, _)| (**k).cmp(key)) {
            Ok(i) => Some(std::mem::replace(&mut self.0[i].1, value)),
            Err(i) => {
                self.0.insert(i, (key.into(), value));
                None
            }
        }
    }

    /// The value of `key`, if set.
    pub fn get(&self, key: &str) -> Option<f64> {
        self.0.binary_search_by(|(k, _)| (**k).cmp(key)).ok().map(|i| self.0[i].1)
    }

    /// Whether `key` is set.
    pub fn contains_key(&self, key: &str) -> bool {
        self.get(key).is_some()
    }

    /// The keys and values in key order.
    pub fn iter(&self) -> impl Iterator<Item = (&str, &f64)> {
        self.0.iter().map(|(k, v)| (&**k, v))
    }
}

impl std::ops::Index<&str> for SetList {
    type Output = f64;
    /// The value of `key`; panics when it is not set, as a map's index does.
    fn index(&self, key: &str) -> &f64 {
        let i = self.0.binary_search_by(|(k, _)| (**k).cmp(key)).unwrap_or_else(|_| panic!("no key `{key}` in the set"));
        &self.0[i].1
    }
}

impl<'a> IntoIterator for &'a SetList {
    type Item = (&'a str, &'a f64);
    type IntoIter = std::iter::Map<std::slice::Iter<'a, (Box<str>, f64)>, fn(&'a (Box<str>, f64)) -> (&'a str, &'a f64)>;
    fn into_iter(self) -> Self::IntoIter {
        self.0.iter().map(|(k, v)| (&**k, v))
    }
}

impl<K: AsRef<str>> FromIterator<(K, f64)> for SetList {
    fn from_iter<I: IntoIterator<Item = (K, f64)>>(iter: I) -> Self {
        let mut s = SetList::new();
        for (k, v) in iter {
            s.insert(k.as_ref(), v);
        }
        s.0.shrink_to_fit();
        s
    }
}

/// As the map it replaces: `{"c": 1.2}`.
impl std::fmt::Debug for SetList {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_map().entries(self.iter()).finish()
    }
}

impl Serialize for SetList {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_map(self.iter())
    }
}

impl<'de> Deserialize<'de> for SetList {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = SetList;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a map")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<SetList, A::Error> {
                let mut s = SetList::new();
                while let Some((k, v)) = map.next_entry::<std::borrow::Cow<'de, str>, f64>()? {
                    s.insert(&k, v);
                }
                s.0.shrink_to_fit();
                Ok(s)
            }
        }
        d.deserialize_map(V)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeMap;

    /// Against the map it replaces: order, last value wins, lookups, serde text, Debug.
    #[test]
    fn behaves_as_the_map_it_replaces() {
        let pairs = [("c", 1.0), ("T1", 0.1), ("b", 2.0), ("c", 1.5), ("M", 0.3), ("T2", 0.7)];
        let list: SetList = pairs.iter().copied().collect();
        let map: BTreeMap<String, f64> = pairs.iter().map(|&(k, v)| (k.to_string(), v)).collect();
        assert_eq!(list.iter().map(|(k, &v)| (k.to_string(), v)).collect::<Vec<_>>(), map.clone().into_iter().collect::<Vec<_>>());
        assert_eq!((list.len(), list["c"], list.get("x"), list.contains_key("T2")), (5, 1.5, None, true));
        assert_eq!(format!("{list:?}"), format!("{map:?}"));
        let text = "c = 1.5\nb = 2.0\nT1 = 0.25\n";
        let (l, m): (SetList, BTreeMap<String, f64>) = (toml::from_str(text).unwrap(), toml::from_str(text).unwrap());
        assert_eq!(toml::to_string(&l).unwrap(), toml::to_string(&m).unwrap());
        assert_eq!(format!("{l:?}"), format!("{m:?}"));
        assert!(toml::from_str::<SetList>("c = \"x\"\n").unwrap_err().to_string().contains("expected f64"));
    }
}
