// Tokens of OpenSCAD's .csg export, each with its 1-based line and column, produced one at a
// time so a gigabyte file never exists as a token array.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

namespace csgray::openscad {

enum class TokenKind : uint8_t {
    End,
    Identifier,  // also true/false/undef/inf/nan and $-names; the parser decides
    Number,
    String,
    LParen, RParen, LBracket, RBracket, LBrace, RBrace,
    Comma, Semicolon, Equals, Minus, Plus,
    Bang, Percent, Hash, Star,  // the modifiers ! % # *
    Error,  // `text` holds the message; line/col the offending place
};

struct Token {
    TokenKind kind = TokenKind::End;
    int line = 1, col = 1;
    std::string_view text;  // the source characters (Identifier, Number); message for Error
    double number = 0;      // Number
    std::string str;        // String, with its escapes decoded
};

// Describes a token for "expected X, found Y" messages.
std::string describe(const Token& t);

class Lexer {
public:
    // `line`, `col`: where src starts in the file its locations are reported in.
    explicit Lexer(std::string_view src, int line = 1, int col = 1);
    Token next();
    // Just after a statement's '(': skips its arguments unread, up to and including the matching
    // ')' (strings and comments respected), for a scan that needs statements, not values.
    // Returns that ')' or an Error.
    Token skip_arguments();

private:
    std::string_view src_;
    size_t pos_ = 0;
    int line_ = 1, col_ = 1;
    std::string error_;  // storage behind an Error token's text

    char peek(size_t ahead = 0) const { return pos_ + ahead < src_.size() ? src_[pos_ + ahead] : '\0'; }
    bool at_end(size_t ahead = 0) const { return pos_ + ahead >= src_.size(); }
    void advance();
    Token error(int line, int col, std::string message);
    bool skip_space_and_comments(Token& err);
    Token lex_number(int line, int col);
    Token lex_string(int line, int col);
};

}  // namespace csgray::openscad
