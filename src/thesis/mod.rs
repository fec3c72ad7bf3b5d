//! The thesis' named presets and studies (Ur-Rehman 2009): the 3-PRR bounds and material
//! (ch. 2), the Orthoglide 5-axis prototype, the wrist and the catalogue motors (ch. 3), the
//! Orthoglide 3-axis of chapter 4.
