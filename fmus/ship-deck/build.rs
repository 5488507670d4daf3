//! The variable table from the hand-written modelDescription, and the link
//! arguments that keep the library's exports to fmi2*.

fn main() {
    fmi2_codegen::generate_tables("../../modelDescription/ShipDeck.xml");
    fmi2_codegen::fmu_link_args();
}
