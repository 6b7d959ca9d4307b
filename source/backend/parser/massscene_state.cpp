// The state of one parse for the mass-scene extensions: made on first use,
// ended by Terminate_Tokenizer. See massscene_glue.h.

// frame.h must always be the first POV file included (pulls in platform config)
#include "backend/frame.h"
#include "backend/parser/massscene_glue.h"

#include <cstdarg>
#include <cstdio>
#include <string>

// this must be the last file included
#include "base/povdebug.h"

namespace pov
{

Parser::Mass_Scene_State& Parser::Mass_Scene()
{
	if (Mass_Scene_Data == NULL)
		Mass_Scene_Data = new Mass_Scene_State;
	return *Mass_Scene_Data;
}

void Parser::Mass_Scene_End()
{
	delete Mass_Scene_Data; // frees any #alternative or #layout a parse error left on Cond_Stack
	Mass_Scene_Data = NULL;
}

void Parser::Mass_Scene_Arrays_Changed()
{
	if (Mass_Scene_Data != NULL)
		++Mass_Scene_Data->array_epoch;
}

namespace
{
std::string Format(const char *format, va_list arguments)
{
	char buffer[1024];
	vsnprintf(buffer, sizeof(buffer), format, arguments);
	return buffer;
}
}

Parser::Mass_Scene_State::Position Parser::Mass_Scene_State::Here(const Parser& parser)
{
	Position at;
	if (parser.Token.FileHandle != NULL)
	{
		at.file = parser.Token.FileHandle->name();
		at.line = parser.Token.Token_File_Pos.lineno;
		at.column = parser.Token.Token_Col_No;
		at.offset = parser.Token.Token_File_Pos.offset;
	}
	return at;
}

void Parser::Mass_Scene_State::Error_At(Parser& parser, const Position& at, const char *format, ...)
{
	va_list arguments;
	va_start(arguments, format);
	const std::string text = Format(format, arguments);
	va_end(arguments);
	if (at.line > 0)
		parser.messageFactory.ErrorAt(POV_EXCEPTION(kParseErr, text.c_str()), at.file.c_str(), at.line, at.column,
		                              at.offset, "%s", text.c_str());
	parser.Error("%s", text.c_str()); // ErrorAt throws; this only without a position
}

void Parser::Mass_Scene_State::Warning_At(Parser& parser, const Position& at, const char *format, ...)
{
	va_list arguments;
	va_start(arguments, format);
	const std::string text = Format(format, arguments);
	va_end(arguments);
	if (at.line > 0)
		parser.messageFactory.WarningAt(0, at.file.c_str(), at.line, at.column, at.offset, "%s", text.c_str());
	else
		parser.Warning(0, "%s", text.c_str());
}

}
