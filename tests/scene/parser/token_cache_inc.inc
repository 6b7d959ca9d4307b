// Included by token_cache_directives.pov from inside a cached loop body.
#declare Included = Included + 1;
