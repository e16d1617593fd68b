# snake7's rough ground for the transfer study: ±1 cm bumps about 0.4 m apart (its wheels are
# 2.5 cm in radius, a link 14 cm long), seeded, over a 20 m square (the scenarios' bounds).
name: rough
gravity: earth
terrain: {amplitude_m: 0.01, wavelength_m: 0.4, seed: 0, size_m: 20.0, resolution_m: 0.05}
