// The state of one parse for the mass-scene extensions: made on first use,
// ended by Terminate_Tokenizer. See massscene_glue.h.

// frame.h must always be the first POV file included (pulls in platform config)
#include "backend/frame.h"
#include "backend/parser/massscene_glue.h"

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

}
