# tests for phantoms/
