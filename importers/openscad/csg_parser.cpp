#include "importers/openscad/csg_parser.h"

#include <cmath>
#include <limits>
#include <utility>

#include "importers/openscad/csg_lexer.h"

namespace csgray::openscad {

namespace {

// An open statement (or bare block) whose children are still being read. Nesting lives in
// this explicit stack, so the depth of the file never reaches the C++ call stack.
struct Open {
    std::string_view name;  // empty for a bare `{ ... }` block, which is no statement
    bool braced;            // false: `name(args) child;`, closed as soon as its one child is
    int line, col;
};

std::string where(int line, int col) { return std::to_string(line) + ":" + std::to_string(col); }

class Parser {
public:
    Parser(std::string_view text, const std::string& file, int max_depth, StatementSink& sink,
           Diagnostics* warnings, TextOrigin origin, bool skim = false)
        : text_(text), lex_(text, origin.line, origin.col), file_(file), max_depth_(max_depth), sink_(sink),
          warnings_(warnings), skim_(skim) {}

    Status run();

private:
    std::string_view text_;
    Lexer lex_;
    const std::string& file_;
    int max_depth_;
    StatementSink& sink_;
    Diagnostics* warnings_;
    bool skim_;  // arguments skipped unread (scan_statements)
    Token buf_[2];
    int buffered_ = 0;
    std::vector<Open> stack_;

    const Token& peek(int k = 0) {
        while (buffered_ <= k) buf_[buffered_++] = lex_.next();
        return buf_[k];
    }
    Token take() {
        peek();
        Token t = std::move(buf_[0]);
        buf_[0] = std::move(buf_[1]);
        --buffered_;
        return t;
    }
    Status fail(const Token& t, const std::string& message) const {
        if (t.kind == TokenKind::Error) return Status::error({file_, t.line, t.col, {}}, std::string(t.text));
        return Status::error({file_, t.line, t.col, {}}, message);
    }
    Status unexpected(const Token& t, const std::string& expected) const {
        return fail(t, "expected " + expected + ", found " + describe(t));
    }

    // Every token's text views text_, so its offset is where it starts.
    size_t end_of(const Token& t) const { return size_t(t.text.data() - text_.data()) + t.text.size(); }
    Status close_top(size_t end) {
        stack_.pop_back();
        return sink_.close(end);
    }
    // A finished statement may be the one child of brace-less parents; those are finished too.
    Status complete(size_t end) {
        while (!stack_.empty() && !stack_.back().braced) {
            Status s = close_top(end);
            if (!s.ok) return s;
        }
        return Status::success();
    }
    Status unclosed(const Token& t) const;
    Status statement();
    Status arguments(Statement& s);
    Status value(Value& v, int depth);
    Status signed_number(Value& v);
};

Status Parser::run() {
    while (true) {
        const Token& t = peek();
        if (t.kind == TokenKind::Error) return fail(t, "");
        if (!stack_.empty() && !stack_.back().braced &&
            (t.kind == TokenKind::End || t.kind == TokenKind::RBrace))
            return unclosed(t);
        if (t.kind == TokenKind::End) {
            if (!stack_.empty()) return unclosed(t);
            return Status::success();
        }
        if (t.kind == TokenKind::RBrace) {
            if (stack_.empty()) return fail(t, "unexpected '}' without a matching '{'");
            const size_t end = end_of(take());
            if (stack_.back().name.empty()) {
                stack_.pop_back();
            } else {
                Status s = close_top(end);
                if (!s.ok) return s;
            }
            Status s = complete(end);
            if (!s.ok) return s;
            continue;
        }
        if (t.kind == TokenKind::Semicolon) {  // an empty statement
            take();
            continue;
        }
        if (t.kind == TokenKind::LBrace) {  // a bare block: its statements belong to the parent
            stack_.push_back({{}, true, t.line, t.col});
            take();
            continue;
        }
        Status s = statement();
        if (!s.ok) return s;
    }
}

Status Parser::unclosed(const Token& t) const {
    const Open& o = stack_.back();
    std::string what = o.name.empty() ? std::string("'{'") : "'" + std::string(o.name) + "'";
    if (!o.braced)
        return fail(t, what + " at " + where(o.line, o.col) + " needs ';' or a child statement, found " +
                           describe(t));
    return fail(t, "unexpected end of input: " + what + " at " + where(o.line, o.col) + " is not closed with '}'");
}

Status Parser::statement() {
    uint8_t mods = 0;
    while (true) {
        TokenKind k = peek().kind;
        if (k == TokenKind::Bang) mods |= kRoot;
        else if (k == TokenKind::Percent) mods |= kBackground;
        else if (k == TokenKind::Hash) mods |= kHighlight;
        else if (k == TokenKind::Star) mods |= kDisable;
        else break;
        take();
    }
    if (peek().kind != TokenKind::Identifier)
        return unexpected(peek(), mods ? "a module name after the modifier" : "a statement");

    if (peek(1).kind == TokenKind::Equals) {
        // Exports contain no assignments; a hand-written `$fn = 32;` changes nothing csgray draws.
        Token name = take();
        if (mods) return fail(name, "a modifier cannot apply to an assignment");
        if (!stack_.empty() && !stack_.back().braced)
            return fail(name, "an assignment cannot be the child of '" + std::string(stack_.back().name) + "'");
        take();
        Value ignored;
        Status s = value(ignored, 0);
        if (!s.ok) return s;
        if (peek().kind != TokenKind::Semicolon) return unexpected(peek(), "';' after the assignment");
        take();
        if (warnings_)
            warnings_->push_back(Diagnostic::warning({file_, name.line, name.col, {}},
                                              "ignoring assignment to '" + std::string(name.text) +
                                                  "': variables are not evaluated"));
        return Status::success();
    }

    Token name = take();
    Statement st;
    st.name = name.text;
    st.line = name.line;
    st.col = name.col;
    st.begin = size_t(name.text.data() - text_.data());
    st.modifiers = mods;
    if (peek().kind != TokenKind::LParen) return unexpected(peek(), "'(' after '" + std::string(name.text) + "'");
    take();
    Status s;
    if (skim_ && buffered_ == 0) {  // nothing read ahead past '(': the lexer stands just after it
        const Token close = lex_.skip_arguments();
        if (close.kind == TokenKind::Error) return fail(close, "");
    } else {
        s = arguments(st);
        if (!s.ok) return s;
    }
    s = sink_.open(st);
    if (!s.ok) return s;

    TokenKind k = peek().kind;
    if (k == TokenKind::Semicolon) {
        const size_t end = end_of(take());
        s = sink_.close(end);
        if (!s.ok) return s;
        return complete(end);
    }
    if (k == TokenKind::LBrace) {
        take();
        stack_.push_back({st.name, true, name.line, name.col});
    } else {
        stack_.push_back({st.name, false, name.line, name.col});  // `name(args) child;`
    }
    return Status::success();
}

Status Parser::arguments(Statement& st) {
    const std::string who = "the arguments of '" + std::string(st.name) + "'";
    if (peek().kind == TokenKind::RParen) {
        take();
        return Status::success();
    }
    while (true) {
        Argument a;
        if (peek().kind == TokenKind::Identifier && peek(1).kind == TokenKind::Equals) {
            Token n = take();
            take();
            a.name = n.text;
            a.line = n.line;
            a.col = n.col;
        } else {
            a.line = peek().line;
            a.col = peek().col;
        }
        Status s = value(a.value, 0);
        if (!s.ok) return s;
        st.args.push_back(std::move(a));
        TokenKind k = peek().kind;
        if (k == TokenKind::Comma) {
            take();
            if (peek().kind == TokenKind::RParen) {
                take();
                return Status::success();
            }
        } else if (k == TokenKind::RParen) {
            take();
            return Status::success();
        } else {
            return unexpected(peek(), "',' or ')' in " + who);
        }
    }
}

// Values recurse only through vectors, and only max_depth_ deep.
Status Parser::value(Value& v, int depth) {
    const Token& t = peek();
    v.line = t.line;
    v.col = t.col;
    switch (t.kind) {
        case TokenKind::Number:
            v.kind = Value::Kind::Number;
            v.number = t.number;
            take();
            return Status::success();
        case TokenKind::Minus:
        case TokenKind::Plus:
            return signed_number(v);
        case TokenKind::String:
            v.kind = Value::Kind::String;
            v.text = take().str;
            return Status::success();
        case TokenKind::Identifier: {
            std::string_view w = t.text;
            if (w == "true" || w == "false") {
                v.kind = Value::Kind::Bool;
                v.boolean = w == "true";
            } else if (w == "undef") {
                v.kind = Value::Kind::Undef;
            } else if (w == "inf" || w == "nan") {  // how the export prints non-finite numbers
                v.kind = Value::Kind::Number;
                v.number = w == "inf" ? std::numeric_limits<double>::infinity()
                                      : std::numeric_limits<double>::quiet_NaN();
            } else {
                return fail(t, "unknown identifier '" + std::string(w) +
                                   "': variables and expressions are not supported");
            }
            take();
            return Status::success();
        }
        case TokenKind::LBracket: {
            if (depth >= max_depth_)
                return fail(t, "values nested deeper than " + std::to_string(max_depth_) + " levels");
            take();
            v.kind = Value::Kind::Vector;
            if (peek().kind == TokenKind::RBracket) {
                take();
                return Status::success();
            }
            while (true) {
                v.items.emplace_back();
                Status s = value(v.items.back(), depth + 1);
                if (!s.ok) return s;
                TokenKind k = peek().kind;
                if (k == TokenKind::Comma) {
                    take();
                    if (peek().kind == TokenKind::RBracket) {
                        take();
                        return Status::success();
                    }
                } else if (k == TokenKind::RBracket) {
                    take();
                    return Status::success();
                } else {
                    return unexpected(peek(), "',' or ']' in a vector");
                }
            }
        }
        default:
            return unexpected(t, "a value");
    }
}

// The export writes negative numbers as '-' and a number (or `-inf`, `-nan`); no other
// expression is evaluated.
Status Parser::signed_number(Value& v) {
    bool negative = false;
    while (peek().kind == TokenKind::Minus || peek().kind == TokenKind::Plus) {
        if (take().kind == TokenKind::Minus) negative = !negative;
    }
    const Token& t = peek();
    double x;
    if (t.kind == TokenKind::Number) {
        x = t.number;
    } else if (t.kind == TokenKind::Identifier && (t.text == "inf" || t.text == "nan")) {
        x = t.text == "inf" ? std::numeric_limits<double>::infinity() : std::numeric_limits<double>::quiet_NaN();
    } else {
        return unexpected(t, "a number after the sign");
    }
    take();
    v.kind = Value::Kind::Number;
    v.number = negative ? -x : x;
    return Status::success();
}

}  // namespace

Status parse_statements(std::string_view text, const std::string& file, int max_value_depth,
                        StatementSink& sink, Diagnostics* warnings, TextOrigin origin) {
    Parser p(text, file, max_value_depth, sink, warnings, origin);
    return p.run();
}

Status scan_statements(std::string_view text, const std::string& file, int max_value_depth, StatementSink& sink,
                       TextOrigin origin) {
    Parser p(text, file, max_value_depth, sink, nullptr, origin, true);
    return p.run();
}

}  // namespace csgray::openscad
