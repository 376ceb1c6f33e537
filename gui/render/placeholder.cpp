namespace si::render {}
