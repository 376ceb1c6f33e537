namespace si::meshing {}
