// si_io translation units are added by the io modules (case files, writers).
namespace si::io {}
