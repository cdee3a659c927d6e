# bifurc::phantoms — procedural vessel trees as CGAL surfaces plus ground truth (issue 3).
