namespace si::driver {}
