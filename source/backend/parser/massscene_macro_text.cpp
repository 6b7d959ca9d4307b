// Macros called from another file than their own (patch 0013). Upstream
// opens the macro's file anew on every call, looking it up in the library
// paths and reading it through a 512-byte buffer; here each file that
// defines a macro keeps its text for the parse, and a call opens a stream
// on that text: no file is opened, and seeks in it are index moves.
//
// The text is the one the macro was defined from. When a file defining
// macros is included again, its new text replaces the old one, as the file
// on disk would for upstream.

// frame.h must always be the first POV file included (pulls in platform config)
#include "backend/frame.h"
#include "backend/parser/massscene_glue.h"

#include <cstdlib>

// this must be the last file included
#include "base/povdebug.h"

namespace pov
{

void Parser::Remember_Macro_Text(const ITextStream *file)
{
	++Mass_Scene().macros_defined;
	if (file->text())
		Mass_Scene().macro_texts[UCS2String(file->name())] = file->text();
}

ITextStream *Parser::Open_Macro_Text(const UCS2 *name)
{
	// POVRAY_MASS_STOCK_PARSER=1: upstream's reopening, for side-by-side timings.
	static const bool stock = (std::getenv("POVRAY_MASS_STOCK_PARSER") != NULL);
	if (stock || Mass_Scene_Data == NULL)
		return NULL;
	std::map<UCS2String, ITextStream::Text>::const_iterator text = Mass_Scene_Data->macro_texts.find(UCS2String(name));
	if (text == Mass_Scene_Data->macro_texts.end())
		return NULL;
	return new ITextStream(name, text->second);
}

}
