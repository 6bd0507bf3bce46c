//! PSINS turntable tables (task 4).
