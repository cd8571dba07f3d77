# procedural scenes (filled by the generator work)
