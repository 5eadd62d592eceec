//! Which names the lab answers to: the guard against DNS rebinding.
//!
//! A page on another site can point its own name at 127.0.0.1 and then talk
//! to the lab as if it were that site. Its requests still carry its own name
//! in `Host` (and, for a `POST`, its own address in `Origin`), so the lab
//! answers only requests addressed to itself: `127.0.0.1:PORT`,
//! `localhost:PORT`, `[::1]:PORT`, the address it listens on (any IP address
//! when it listens on all of them, `0.0.0.0` or `::`), and the names it was
//! told to answer to ([`AllowedHost`], `--allow-host`). Everything else is
//! refused with 403 and `FORBIDDEN_HOST`.

use std::fmt;
use std::net::{IpAddr, Ipv4Addr, Ipv6Addr, SocketAddr};
use std::str::FromStr;

use hyper::header::{HeaderMap, HOST, ORIGIN};
use hyper::http::uri::Authority;
use hyper::{Method, Uri};

use crate::error::{Error, ErrorCode, Problem};

/// Another name the lab answers to (`--allow-host`), e.g. `lab.example`
/// (on any port) or `lab.example:8080` (on that port only); host names,
/// IPv4 addresses and bracketed IPv6 addresses (`[fe80::1]`) are accepted.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AllowedHost {
    /// The name, lower case (IPv6 addresses in brackets).
    name: String,
    /// The one port, or `None` for any.
    port: Option<u16>,
}

impl FromStr for AllowedHost {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        let rule = "a host name or IP address, optionally with :PORT (e.g. lab.example or lab.example:8080)";
        let bad = |why: &str| format!("{s:?} is not {rule}: {why}");
        if s.contains(['@', '/', '?', '#']) {
            return Err(bad("only a name and a port, nothing else"));
        }
        let authority = Authority::from_str(s).map_err(|e| bad(&e.to_string()))?;
        let host = authority.host();
        if let Some(v6) = host.strip_prefix('[').and_then(|h| h.strip_suffix(']')) {
            v6.parse::<Ipv6Addr>()
                .map_err(|_| bad("the part in brackets is not an IPv6 address"))?;
        } else if host.is_empty()
            || host.len() > 253
            || !host
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '.' | '_'))
        {
            return Err(bad(
                "a name has only letters, digits, '-', '.' and '_' (at most 253)",
            ));
        }
        let port = match s[host.len()..].strip_prefix(':') {
            None => None,
            Some(p) => match p.parse::<u16>() {
                Ok(n) if n > 0 => Some(n),
                _ => return Err(bad("the port must be 1..=65535")),
            },
        };
        Ok(AllowedHost {
            name: host.to_ascii_lowercase(),
            port,
        })
    }
}

impl fmt::Display for AllowedHost {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.port {
            Some(p) => write!(f, "{}:{p}", self.name),
            None => f.write_str(&self.name),
        }
    }
}

/// The names one lab server answers to.
pub(crate) struct Hosts {
    /// The address listened on.
    addr: SocketAddr,
    /// The names added with [`AllowedHost`].
    extra: Vec<AllowedHost>,
}

impl Hosts {
    pub(crate) fn new(addr: SocketAddr, extra: Vec<AllowedHost>) -> Self {
        Hosts { addr, extra }
    }

    /// Whether `host` (a name or address, IPv6 in brackets) on `port` (none:
    /// the default port) is the lab.
    fn allows(&self, host: &str, port: Option<u16>) -> bool {
        let ours = self.addr.port();
        let own_port = port == Some(ours) || (port.is_none() && ours == 80);
        let host = host.to_ascii_lowercase();
        let ip = match host.strip_prefix('[').and_then(|h| h.strip_suffix(']')) {
            Some(v6) => v6.parse::<Ipv6Addr>().ok().map(IpAddr::V6),
            None => host.parse::<Ipv4Addr>().ok().map(IpAddr::V4),
        };
        let own_name = match ip {
            Some(ip) => {
                ip == IpAddr::V4(Ipv4Addr::LOCALHOST)
                    || ip == IpAddr::V6(Ipv6Addr::LOCALHOST)
                    || ip == self.addr.ip()
                    || self.addr.ip().is_unspecified()
            }
            None => host == "localhost",
        };
        (own_name && own_port)
            || self.extra.iter().any(|a| {
                a.name == host
                    && match a.port {
                        None => true,
                        Some(p) => port == Some(p) || (port.is_none() && p == 80),
                    }
            })
    }

    /// What the refusal says the lab answers to.
    fn rule(&self) -> String {
        let port = self.addr.port();
        let mut names = format!("127.0.0.1:{port}, localhost:{port}, [::1]:{port}");
        match self.addr.ip() {
            ip if ip.is_unspecified() => names.push_str(&format!(", any IP address:{port}")),
            ip if ip.is_loopback() => {}
            IpAddr::V4(ip) => names.push_str(&format!(", {ip}:{port}")),
            IpAddr::V6(ip) => names.push_str(&format!(", [{ip}]:{port}")),
        }
        for a in &self.extra {
            names.push_str(&format!(", {a}"));
        }
        format!(
            "the lab answers only requests addressed to itself ({names}); \
             `lightlab serve --allow-host NAME` serves it under another name"
        )
    }

    /// Checks that a request is addressed to the lab (`Host`, and the
    /// request target when it is an absolute URL) and, for anything but
    /// `GET` and `HEAD`, that it does not come from a page of another site
    /// (`Origin`). A request without `Origin` (not from a browser page) is
    /// not refused for it.
    pub(crate) fn check(
        &self,
        method: &Method,
        uri: &Uri,
        headers: &HeaderMap,
    ) -> Result<(), Error> {
        let refuse = |field: &str, value: &str| {
            Error::one(
                Problem::new(ErrorCode::ForbiddenHost, self.rule())
                    .field(field)
                    .value(short(value)),
            )
        };
        if let Some(authority) = uri.authority() {
            if !self.allows_authority(authority.as_str(), None) {
                return Err(refuse("Host", authority.as_str()));
            }
        }
        let mut hosts = headers.get_all(HOST).iter().peekable();
        if hosts.peek().is_none() && uri.authority().is_none() {
            return Err(refuse("Host", "(none)"));
        }
        for host in hosts {
            let text = String::from_utf8_lossy(host.as_bytes());
            if !self.allows_authority(&text, None) {
                return Err(refuse("Host", &text));
            }
        }
        if matches!(*method, Method::GET | Method::HEAD) {
            return Ok(());
        }
        for origin in headers.get_all(ORIGIN) {
            let text = String::from_utf8_lossy(origin.as_bytes());
            if !self.allows_origin(&text) {
                return Err(refuse("Origin", &text));
            }
        }
        Ok(())
    }

    /// `host[:port]` as in `Host`; `default_port` for none given.
    fn allows_authority(&self, text: &str, default_port: Option<u16>) -> bool {
        if text.contains('@') {
            return false;
        }
        match Authority::from_str(text) {
            Ok(a) => self.allows(a.host(), a.port_u16().or(default_port)),
            Err(_) => false,
        }
    }

    /// `scheme://host[:port]` as in `Origin` (`null` is never the lab).
    fn allows_origin(&self, text: &str) -> bool {
        let Ok(uri) = Uri::from_str(text) else {
            return false;
        };
        let default_port = match uri.scheme_str() {
            Some("http") => 80,
            Some("https") => 443,
            _ => return false,
        };
        let bare = matches!(uri.path_and_query().map(|p| p.as_str()), None | Some("/"));
        bare && uri
            .authority()
            .is_some_and(|a| self.allows_authority(a.as_str(), Some(default_port)))
    }
}

/// At most 200 characters of `s`, for echoing back in problems.
fn short(s: &str) -> String {
    if s.chars().count() <= 200 {
        s.to_string()
    } else {
        let mut t: String = s.chars().take(200).collect();
        t.push('…');
        t
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hosts(addr: &str, extra: &[&str]) -> Hosts {
        Hosts::new(
            addr.parse().unwrap(),
            extra.iter().map(|e| e.parse().unwrap()).collect(),
        )
    }

    fn host_ok(h: &Hosts, host: &str) -> bool {
        let mut headers = HeaderMap::new();
        headers.insert(HOST, host.parse().unwrap());
        h.check(&Method::GET, &Uri::from_static("/"), &headers)
            .is_ok()
    }

    fn origin_ok(h: &Hosts, origin: &str) -> bool {
        let mut headers = HeaderMap::new();
        headers.insert(HOST, "127.0.0.1:7878".parse().unwrap());
        headers.insert(ORIGIN, origin.parse().unwrap());
        h.check(&Method::POST, &Uri::from_static("/api/render"), &headers)
            .is_ok()
    }

    #[test]
    fn the_lab_answers_to_its_own_names_on_its_own_port() {
        let h = hosts("127.0.0.1:7878", &[]);
        for ok in [
            "127.0.0.1:7878",
            "localhost:7878",
            "LocalHost:7878",
            "[::1]:7878",
            "[0:0:0:0:0:0:0:1]:7878",
        ] {
            assert!(host_ok(&h, ok), "{ok}");
        }
        for bad in [
            "evil.example",
            "evil.example:7878",
            "127.0.0.1:7879",
            "127.0.0.1",
            "localhost",
            "localhost.evil.example:7878",
            "127.0.0.2:7878",
            "user@127.0.0.1:7878",
            "",
        ] {
            assert!(!host_ok(&h, bad), "{bad}");
        }
        // No Host at all.
        assert!(h
            .check(&Method::GET, &Uri::from_static("/"), &HeaderMap::new())
            .is_err());
        // An absolute request target names the host too.
        let mut headers = HeaderMap::new();
        headers.insert(HOST, "127.0.0.1:7878".parse().unwrap());
        let uri = Uri::from_static("http://evil.example:7878/");
        assert!(h.check(&Method::GET, &uri, &headers).is_err());
    }

    #[test]
    fn port_80_may_be_left_out_and_other_addresses_are_named_by_the_bind() {
        assert!(host_ok(&hosts("127.0.0.1:80", &[]), "localhost"));
        let lan = hosts("192.168.1.5:7878", &[]);
        assert!(host_ok(&lan, "192.168.1.5:7878"));
        assert!(!host_ok(&lan, "192.168.1.6:7878"));
        let all = hosts("0.0.0.0:7878", &[]);
        assert!(host_ok(&all, "192.168.1.6:7878"));
        assert!(host_ok(&all, "[fe80::1]:7878"));
        assert!(!host_ok(&all, "evil.example:7878"));
    }

    #[test]
    fn allowed_names_are_served_on_any_port_or_their_own() {
        let h = hosts("127.0.0.1:7878", &["Lab.Example", "pinned.example:8443"]);
        assert!(host_ok(&h, "lab.example"));
        assert!(host_ok(&h, "lab.example:443"));
        assert!(host_ok(&h, "pinned.example:8443"));
        assert!(!host_ok(&h, "pinned.example:8444"));
        assert!(!host_ok(&h, "evil.example:7878"));
        assert!(origin_ok(&h, "https://lab.example"));
        assert!(origin_ok(&h, "https://pinned.example:8443"));
        assert!(!origin_ok(&h, "https://pinned.example"));
    }

    #[test]
    fn a_post_from_another_site_is_refused() {
        let h = hosts("127.0.0.1:7878", &[]);
        assert!(origin_ok(&h, "http://127.0.0.1:7878"));
        assert!(origin_ok(&h, "http://localhost:7878"));
        for bad in [
            "http://evil.example",
            "http://evil.example:7878",
            "http://127.0.0.1:7879",
            "null",
            "file://",
            "ftp://127.0.0.1:7878",
            "http://127.0.0.1:7878/path",
        ] {
            assert!(!origin_ok(&h, bad), "{bad}");
        }
        // GET is not refused for its Origin (it changes nothing).
        let mut headers = HeaderMap::new();
        headers.insert(HOST, "127.0.0.1:7878".parse().unwrap());
        headers.insert(ORIGIN, "http://evil.example".parse().unwrap());
        assert!(h
            .check(&Method::GET, &Uri::from_static("/"), &headers)
            .is_ok());
        let err = h
            .check(&Method::POST, &Uri::from_static("/api/render"), &headers)
            .unwrap_err();
        let p = &err.problems[0];
        assert_eq!(p.code, ErrorCode::ForbiddenHost);
        assert_eq!(p.field.as_deref(), Some("Origin"));
        assert_eq!(p.value.as_deref(), Some("http://evil.example"));
    }

    #[test]
    fn allowed_host_names_are_checked() {
        for ok in [
            "lab.example",
            "lab.example:8080",
            "10.0.0.2",
            "[fe80::1]:80",
            "my_host",
        ] {
            let a: AllowedHost = ok.parse().unwrap();
            assert_eq!(a.to_string(), ok.to_ascii_lowercase());
        }
        for bad in [
            "",
            "lab.example:0",
            "lab.example:99999",
            "http://lab.example",
            "lab.example/x",
            "user@lab.example",
            "[nope]",
            "lab example",
            "lab.example:",
        ] {
            let err = bad
                .parse::<AllowedHost>()
                .expect_err(&format!("{bad:?} is refused"));
            assert!(err.contains("is not a host name"), "{bad}: {err}");
        }
    }
}
