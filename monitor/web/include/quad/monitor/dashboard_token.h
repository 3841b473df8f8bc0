// The dashboard's write token: the secret a request must carry to change anything in the run
// (POST /api/..., quad/monitor/dashboard_server.h). Made at random when the run starts, kept in
// OUT/dashboard.token (mode 0600: only its owner reads it) and handed to the page once, in the
// address the launcher prints (http://HOST:PORT/#token=...; a fragment never reaches a server's
// log). Reads stay open.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace quad {

// 32 random bytes from OpenSSL's generator, as 64 hex digits. Throws std::runtime_error when the
// generator fails.
std::string make_dashboard_token();

// Writes `token` into `path`, created with mode 0600 (a symlink in the way is refused). Throws
// std::runtime_error naming the path.
void write_dashboard_token(const std::filesystem::path& path, const std::string& token);

// The token in `path` (its first line); throws std::runtime_error naming the path when it cannot
// be read or holds no token.
std::string read_dashboard_token(const std::filesystem::path& path);

// Whether `given` equals `secret`, in a time that does not depend on where they differ.
bool same_token(const std::string& given, const std::string& secret);

// The HTTP status that refuses a write request, or 0 to let it through: 403 when writing is off
// (no token) or the request comes from a page of another origin (an Origin header that is not
// http://<Host>), 401 when its Authorization is not "Bearer <token>".
int write_refusal(const std::string& token, const std::string& authorization,
                  const std::string& origin, const std::string& host);

// Whether a request's Host header names this dashboard, against DNS rebinding (a page of
// another site whose name is made to resolve to this address would read the live state):
// an IP literal (a.b.c.d or [v6]; a name cannot be rebound when none is used), "localhost" or
// a name under .localhost, or one of `names` (this machine's host name, --http-host), each
// with or without ":port". An empty header (HTTP/1.0, no browser) passes. Names compare
// case-insensitively.
bool host_allowed(const std::string& host_header, const std::vector<std::string>& names);

}  // namespace quad
