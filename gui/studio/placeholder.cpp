namespace si::studio {}
