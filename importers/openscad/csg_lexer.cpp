#include "importers/openscad/csg_lexer.h"

#include <charconv>
#include <cstdio>
#include <limits>

namespace csgray::openscad {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_ident_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == '$'; }
bool is_ident_char(char c) { return is_ident_start(c) || is_digit(c); }

std::string printable(char c) {
    unsigned char u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) return std::string("'") + c + "'";
    char buf[16];
    std::snprintf(buf, sizeof buf, "byte 0x%02x", u);
    return buf;
}

void append_utf8(std::string& out, uint32_t cp) {
    if (cp < 0x80) {
        out += char(cp);
    } else if (cp < 0x800) {
        out += char(0xc0 | (cp >> 6));
        out += char(0x80 | (cp & 0x3f));
    } else if (cp < 0x10000) {
        out += char(0xe0 | (cp >> 12));
        out += char(0x80 | ((cp >> 6) & 0x3f));
        out += char(0x80 | (cp & 0x3f));
    } else {
        out += char(0xf0 | (cp >> 18));
        out += char(0x80 | ((cp >> 12) & 0x3f));
        out += char(0x80 | ((cp >> 6) & 0x3f));
        out += char(0x80 | (cp & 0x3f));
    }
}

int hex_value(char c) {
    if (is_digit(c)) return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// from_chars reports out_of_range without a value. OpenSCAD (strtod) gives +-inf on overflow and 0
// on underflow, so decide which it was from the decimal exponent of the first significant digit.
double out_of_range_value(std::string_view s) {
    size_t i = 0;
    long digits_before_point = 0;  // significant digits before '.'
    long leading_fraction_zeros = 0;
    bool seen_nonzero = false, in_fraction = false;
    for (; i < s.size() && s[i] != 'e' && s[i] != 'E'; ++i) {
        char c = s[i];
        if (c == '.') { in_fraction = true; continue; }
        if (!seen_nonzero && c == '0') {
            if (in_fraction) ++leading_fraction_zeros;
            continue;
        }
        seen_nonzero = true;
        if (!in_fraction) ++digits_before_point;
    }
    if (!seen_nonzero) return 0;
    long exponent = 0;
    if (i < s.size()) {
        std::string_view e = s.substr(i + 1);
        bool negative = !e.empty() && e[0] == '-';
        if (!e.empty() && (e[0] == '-' || e[0] == '+')) e.remove_prefix(1);
        for (char c : e) {
            exponent = exponent * 10 + (c - '0');
            if (exponent > 100000) break;  // far past any double's range either way
        }
        if (negative) exponent = -exponent;
    }
    long magnitude = exponent + (digits_before_point > 0 ? digits_before_point : -leading_fraction_zeros);
    return magnitude > 0 ? std::numeric_limits<double>::infinity() : 0.0;
}

}  // namespace

std::string describe(const Token& t) {
    switch (t.kind) {
        case TokenKind::End: return "end of input";
        case TokenKind::Identifier: return "'" + std::string(t.text) + "'";
        case TokenKind::Number: return "number " + std::string(t.text);
        case TokenKind::String: return "a string";
        case TokenKind::LParen: return "'('";
        case TokenKind::RParen: return "')'";
        case TokenKind::LBracket: return "'['";
        case TokenKind::RBracket: return "']'";
        case TokenKind::LBrace: return "'{'";
        case TokenKind::RBrace: return "'}'";
        case TokenKind::Comma: return "','";
        case TokenKind::Semicolon: return "';'";
        case TokenKind::Equals: return "'='";
        case TokenKind::Minus: return "'-'";
        case TokenKind::Plus: return "'+'";
        case TokenKind::Bang: return "'!'";
        case TokenKind::Percent: return "'%'";
        case TokenKind::Hash: return "'#'";
        case TokenKind::Star: return "'*'";
        case TokenKind::Error: return std::string(t.text);
    }
    return "?";
}

Lexer::Lexer(std::string_view src, int line, int col) : src_(src), line_(line), col_(col) {
    if (src_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // a UTF-8 byte order mark is not content
}

void Lexer::advance() {
    if (src_[pos_] == '\n') {
        ++line_;
        col_ = 1;
    } else {
        ++col_;
    }
    ++pos_;
}

Token Lexer::error(int line, int col, std::string message) {
    error_ = std::move(message);
    Token t;
    t.kind = TokenKind::Error;
    t.line = line;
    t.col = col;
    t.text = error_;
    pos_ = src_.size();  // every later call reports End; the parser stops at the first error anyway
    return t;
}

bool Lexer::skip_space_and_comments(Token& err) {
    while (!at_end()) {
        char c = peek();
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
            advance();
        } else if (c == '/' && peek(1) == '/') {
            while (!at_end() && peek() != '\n') advance();
        } else if (c == '/' && peek(1) == '*') {
            int line = line_, col = col_;
            advance();
            advance();
            while (!at_end() && !(peek() == '*' && peek(1) == '/')) advance();
            if (at_end()) {
                err = error(line, col, "unterminated /* comment");
                return false;
            }
            advance();
            advance();
        } else {
            break;
        }
    }
    return true;
}

Token Lexer::skip_arguments() {
    const int line = line_, col = col_;
    int depth = 1;
    while (!at_end()) {
        const char c = peek();
        if (c == '"') {
            Token s = lex_string(line_, col_);
            if (s.kind == TokenKind::Error) return s;
            continue;
        }
        if (c == '/' && (peek(1) == '/' || peek(1) == '*')) {
            Token err;
            if (!skip_space_and_comments(err)) return err;
            continue;
        }
        if (c == '(') {
            ++depth;
        } else if (c == ')' && --depth == 0) {
            Token t;
            t.kind = TokenKind::RParen;
            t.line = line_;
            t.col = col_;
            t.text = src_.substr(pos_, 1);
            advance();
            return t;
        }
        advance();
    }
    return error(line, col, "unexpected end of input: the arguments starting here are not closed with ')'");
}

Token Lexer::next() {
    Token err;
    if (!skip_space_and_comments(err)) return err;
    Token t;
    t.line = line_;
    t.col = col_;
    if (at_end()) return t;
    char c = peek();
    if (is_digit(c) || (c == '.' && is_digit(peek(1)))) return lex_number(line_, col_);
    if (c == '"') return lex_string(line_, col_);
    if (is_ident_start(c)) {
        size_t start = pos_;
        while (!at_end() && is_ident_char(peek())) advance();
        t.kind = TokenKind::Identifier;
        t.text = src_.substr(start, pos_ - start);
        return t;
    }
    switch (c) {
        case '(': t.kind = TokenKind::LParen; break;
        case ')': t.kind = TokenKind::RParen; break;
        case '[': t.kind = TokenKind::LBracket; break;
        case ']': t.kind = TokenKind::RBracket; break;
        case '{': t.kind = TokenKind::LBrace; break;
        case '}': t.kind = TokenKind::RBrace; break;
        case ',': t.kind = TokenKind::Comma; break;
        case ';': t.kind = TokenKind::Semicolon; break;
        case '=': t.kind = TokenKind::Equals; break;
        case '-': t.kind = TokenKind::Minus; break;
        case '+': t.kind = TokenKind::Plus; break;
        case '!': t.kind = TokenKind::Bang; break;
        case '%': t.kind = TokenKind::Percent; break;
        case '#': t.kind = TokenKind::Hash; break;
        case '*': t.kind = TokenKind::Star; break;
        default: return error(line_, col_, "unexpected character " + printable(c));
    }
    t.text = src_.substr(pos_, 1);
    advance();
    return t;
}

// OpenSCAD's number syntax: digits, an optional fraction, an optional exponent (no sign: a leading
// '-' is a separate token).
Token Lexer::lex_number(int line, int col) {
    size_t start = pos_;
    while (is_digit(peek())) advance();
    if (peek() == '.') {
        advance();
        while (is_digit(peek())) advance();
    }
    if ((peek() == 'e' || peek() == 'E') &&
        (is_digit(peek(1)) || ((peek(1) == '+' || peek(1) == '-') && is_digit(peek(2))))) {
        advance();
        if (peek() == '+' || peek() == '-') advance();
        while (is_digit(peek())) advance();
    }
    Token t;
    t.kind = TokenKind::Number;
    t.line = line;
    t.col = col;
    t.text = src_.substr(start, pos_ - start);
    auto [ptr, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), t.number);
    if (ec == std::errc::result_out_of_range) {
        t.number = out_of_range_value(t.text);
    } else if (ec != std::errc() || ptr != t.text.data() + t.text.size()) {
        return error(line, col, "malformed number '" + std::string(t.text) + "'");
    }
    return t;
}

// Escapes as OpenSCAD's lexer knows them. Note that 2021.01 writes strings into .csg files without
// escaping them, so a quote inside text() comes out as a syntax error here; text() is not
// supported anyway.
Token Lexer::lex_string(int line, int col) {
    Token t;
    t.kind = TokenKind::String;
    t.line = line;
    t.col = col;
    advance();  // the opening quote
    while (true) {
        if (at_end()) return error(line, col, "unterminated string");
        char c = peek();
        if (c == '"') {
            advance();
            return t;
        }
        if (c != '\\') {
            t.str += c;
            advance();
            continue;
        }
        advance();
        if (at_end()) return error(line, col, "unterminated string");
        char e = peek();
        advance();
        switch (e) {
            case 'n': t.str += '\n'; break;
            case 't': t.str += '\t'; break;
            case 'r': t.str += '\r'; break;
            case '\\': t.str += '\\'; break;
            case '"': t.str += '"'; break;
            case 'x': {
                int hi = hex_value(peek()), lo = hi >= 0 ? hex_value(peek(1)) : -1;
                if (hi < 0 || lo < 0) {
                    t.str += "\\x";
                    break;
                }
                advance();
                advance();
                t.str += char(hi * 16 + lo);
                break;
            }
            case 'u':
            case 'U': {
                int n = e == 'u' ? 4 : 6;
                uint32_t cp = 0;
                int k = 0;
                for (; k < n && hex_value(peek(k)) >= 0; ++k) cp = cp * 16 + uint32_t(hex_value(peek(k)));
                if (k < n || cp > 0x10ffff) {
                    t.str += '\\';
                    t.str += e;
                    break;
                }
                for (int i = 0; i < n; ++i) advance();
                append_utf8(t.str, cp);
                break;
            }
            default:  // unknown escapes stay as written, as in OpenSCAD
                t.str += '\\';
                t.str += e;
                break;
        }
    }
}

}  // namespace csgray::openscad
