// The token cache (patch 0017). POV-Ray 3.7 runs a macro or a #while/#for
// pass by seeking back in its file and tokenising the text again, character
// by character. Here the tokenizer's reading of text read before is kept:
// from a stream position, what it skipped (spaces, comments), the token's
// characters, kind, value and column, where the stream then stands. The
// next time the tokenizer starts at the same position it moves the stream
// there at once; what the token means (an identifier's symbol, a directive,
// a macro call) is found anew by upstream's code, as on a first reading.
//
// The key is the state the characters are read from: the text (the bytes
// a stream holds in memory, patch 0013), the offset and the character
// pushed back. Line and column counters are kept as what reading did to
// them: moved on by so much, or restarted by a newline at so much (upstream
// does not restore the column on a seek, so it differs between calls). A
// replay leaves the stream, line, column and String as reading would. Only
// text behind the farthest position read so far is recorded: a file read
// once keeps nothing. A token whose reading met the end of its file,
// failed, or was too long is not kept, and is read as upstream reads it;
// so are all tokens past the first MAX_LEXEMES kept.

// frame.h must always be the first POV file included (pulls in platform config)
#include "backend/frame.h"
#include "backend/parser/parse.h"

#include <cstdlib>
#include <cstring>
#include <deque>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

// this must be the last file included
#include "base/povdebug.h"

namespace pov
{

namespace
{
const unsigned int NO_LEXEME = 0xffffffffu;
// At most this many tokens kept in a parse (some 200 bytes each): a huge
// macro body, a mesh in a macro say, is read as upstream reads it past it.
const size_t MAX_LEXEMES = 1000000;

// A column after a token: restarted by a newline at `value`, or the column
// before it plus `value`.
struct Column_Move
{
	bool restarted;
	int value;
	int From(int before) const { return restarted ? value : before + value; }
};
Column_Move Move(int before, int after, bool restarted)
{
	Column_Move m = { restarted, restarted ? after : after - before };
	return m;
}
}

struct Parser::Token_Cache
{
	struct Lexeme
	{
		unsigned long long key;
		unsigned int next;       // the lexeme read after it last time
		ITextStream::Cursor end; // end.lineno: lines crossed
		Column_Move echo;        // Echo_Indx after it
		Column_Move col;         // the token's column
		Replayed_Lexeme token;   // token.Text in Text_Lexemes::strings
	};

	// The lexemes of one text.
	struct Text_Lexemes
	{
		std::weak_ptr<const std::vector<unsigned char> > text;
		POV_ULONG read_to;
		std::vector<Lexeme> lexemes;
		std::deque<std::string> strings; // the tokens' texts, never moved
		std::unordered_map<unsigned long long, unsigned int> at;
		unsigned int last;
		Text_Lexemes() : read_to(0), last(NO_LEXEME) {}
	};

	// Keyed by the text's address; the weak pointer tells a text freed and
	// another made at its address.
	std::unordered_map<const void *, Text_Lexemes> texts;
	ITextStream::Text current_text; // held, so no other text takes its address
	Text_Lexemes *current;

	size_t recorded; // lexemes kept in this parse
	unsigned long long pending_key;
	POV_LONG pending_line;
	int pending_echo;
	unsigned int pending_newlines;

	Token_Cache() : current(NULL), recorded(0), pending_key(0), pending_line(0), pending_echo(0), pending_newlines(0) {}

	void Switch_To(const ITextStream::Text& text)
	{
		current_text = text;
		std::unordered_map<const void *, Text_Lexemes>::iterator found = texts.find(text.get());
		if (found == texts.end())
		{
			if (texts.size() >= 32)
				Forget_Freed_Texts();
			found = texts.insert(std::make_pair(text.get(), Text_Lexemes())).first;
			found->second.text = text;
		}
		else if (found->second.text.lock() != text)
		{
			found->second = Text_Lexemes();
			found->second.text = text;
		}
		current = &found->second;
	}

	void Forget_Freed_Texts()
	{
		for (std::unordered_map<const void *, Text_Lexemes>::iterator t = texts.begin(); t != texts.end(); )
		{
			if (t->second.text.expired())
				t = texts.erase(t);
			else
				++t;
		}
	}
};

void Parser::Start_Token_Cache()
{
	// POVRAY_MASS_STOCK_PARSER=1: upstream's tokenizing, for side-by-side timings.
	static const bool stock = (std::getenv("POVRAY_MASS_STOCK_PARSER") != NULL);
	delete Token_Replay;
	Token_Replay = stock ? NULL : new Token_Cache;
	Lexeme_Pending = false;
}

void Parser::End_Token_Cache()
{
	delete Token_Replay;
	Token_Replay = NULL;
	Lexeme_Pending = false;
}

const Parser::Replayed_Lexeme *Parser::Replay_Lexeme(int& Col)
{
	ITextStream *file = Input_File->In_File;
	if ((file == NULL) || Got_EOF || Lexeme_Pending)
		return NULL;
	const ITextStream::Text& text = file->text();
	if (!text)
		return NULL;
	Token_Cache& cache = *Token_Replay;
	if (text.get() != cache.current_text.get())
		cache.Switch_To(text);
	Token_Cache::Text_Lexemes& here = *cache.current;

	const ITextStream::Cursor at = file->cursor();
	if (at.offset >= here.read_to)
	{
		here.read_to = at.offset; // read for the first time: nothing to keep
		here.last = NO_LEXEME;
		return NULL;
	}
	// A held text has at most 256 MiB; the pushed-back character is EOF or a byte.
	const unsigned long long key = ((unsigned long long)at.offset << 9) | (unsigned long long)(at.unget + 1);

	unsigned int found = NO_LEXEME;
	if (here.last != NO_LEXEME)
	{
		const unsigned int next = here.lexemes[here.last].next;
		if ((next != NO_LEXEME) && (here.lexemes[next].key == key))
			found = next;
	}
	if (found == NO_LEXEME)
	{
		std::unordered_map<unsigned long long, unsigned int>::const_iterator f = here.at.find(key);
		if (f == here.at.end())
		{
			if (cache.recorded >= MAX_LEXEMES)
				return NULL;
			Lexeme_Pending = true;
			cache.pending_key = key;
			cache.pending_line = at.lineno;
			cache.pending_echo = Echo_Indx;
			cache.pending_newlines = Echo_Newlines;
			return NULL;
		}
		found = f->second;
		if (here.last != NO_LEXEME)
			here.lexemes[here.last].next = found;
	}
	here.last = found;

	const Token_Cache::Lexeme& lexeme = here.lexemes[found];
	ITextStream::Cursor end = lexeme.end;
	end.lineno += at.lineno;
	file->move_to(end);
	Col = lexeme.col.From(Echo_Indx);
	Echo_Indx = lexeme.echo.From(Echo_Indx);
	return &lexeme.token;
}

void Parser::Record_Lexeme(int Kind, TOKEN Id, int Col, SYM_ENTRY *Reserved, int Hash)
{
	Lexeme_Pending = false;
	ITextStream *file = Input_File->In_File;
	Token_Cache& cache = *Token_Replay;
	if (Got_EOF || (file == NULL) || (cache.current == NULL) || (file->text().get() != cache.current_text.get()))
		return;
	Token_Cache::Text_Lexemes& here = *cache.current;

	Token_Cache::Lexeme lexeme;
	lexeme.key = cache.pending_key;
	lexeme.end = file->cursor();
	lexeme.end.lineno -= cache.pending_line;
	lexeme.echo = Move(cache.pending_echo, Echo_Indx, Echo_Newlines != cache.pending_newlines);
	lexeme.col = Move(cache.pending_echo, Col, Col_Newlines != cache.pending_newlines);
	lexeme.next = NO_LEXEME;
	Replayed_Lexeme& token = lexeme.token;
	token.Kind = Kind;
	token.Id = Id;
	token.Value = (Kind == LEXEME_FLOAT) ? Token.Token_Float : 0.0;
	token.Reserved = Reserved;
	token.Hash = Hash;
	token.String_Index = String_Index;

	const unsigned int index = (unsigned int)here.lexemes.size();
	if (!here.at.insert(std::make_pair(lexeme.key, index)).second)
		return;
	if (Kind == LEXEME_STRING)
		here.strings.push_back(std::string(String, String_Index - 1)); // End_String counted its 0
	else
		here.strings.push_back(std::string(String));
	token.Text = here.strings.back().c_str();
	token.Length = (int)here.strings.back().size();
	here.lexemes.push_back(lexeme);
	++cache.recorded;
	if (here.last != NO_LEXEME)
		here.lexemes[here.last].next = index;
	here.last = index;
}

}
