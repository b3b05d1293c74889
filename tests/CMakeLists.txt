# tests added below
