"""Domain randomisation: one seeded draw of the conditions a frame is rendered in.

A detector trained on one blue sedan under one sun in clean frames learns that picture,
not "a car seen by a drone". Each randomised frame draws (:func:`draw_conditions`):

- **the paint**, from the colours new cars are sold in, at about their market shares
  (:data:`PAINTS`; source: Axalta's Global Automotive Color Popularity Report 2022, the
  world's new cars of 2022: white 35 %, black 19 %, grey 17 %, silver 10 %, blue 7 %,
  red 7 %, beige/brown 2 %, green 2 %, yellow/gold 1 %), each family a range of shades;
- **the body** (:data:`matfly_core.scenario.car_bodies.BODIES`: sedan, hatchback, estate, SUV,
  pick-up, each at a real car's size), all equally likely;
- **the light**: the sun's azimuth (any) and elevation (15-75 degrees), the ambient share
  (0.30-0.65: a hazy or a clear day), the sky's colours within +-12 levels;
- **the clutter**: one of ``clutter_layouts`` roadside layouts (trees, buildings, parked
  vehicles), each the default world built from its own seed;
- **the camera** (:class:`~matfly_core.rendering.effects.Effects`): sensor noise, blur,
  vignetting, exposure, gamma and JPEG compression in the ranges of a real onboard camera
  (each switched on for a share of the frames, see :class:`RandomizeParams`), with the
  frame's own noise seed;
- **the ground's look** (:class:`~matfly_core.rendering.ground_look.GroundLook`, off in
  :class:`RandomizeParams`' defaults, on in :data:`REALISTIC`): the car's cast shadow from
  the frame's sun, the dark contact shadow under it, and the grain of the asphalt and the
  grass, each strength drawn per frame.

Every draw depends only on the numpy Generator it is given, so a frame's conditions are
a function of (seed, frame): the same seed gives the same frames whatever the number of
workers. :meth:`Conditions.row` is the frame's draw as CSV columns, written beside its
label so that any result can be split by condition.
"""
from __future__ import annotations

import colorsys
import math
from dataclasses import asdict, dataclass, field
from typing import Callable

import numpy as np
import trimesh

from ..scenario.car_bodies import BODIES, make_car, with_details
from ..rendering.ground_look import GroundLook
from ..rendering.effects import Effects
from ..scenario.world import Sky, World

__all__ = ["Paint", "PAINTS", "PAINT_SOURCE", "paint_names", "draw_paint", "RandomizeParams", "Conditions",
           "draw_conditions", "paper_conditions", "ConditionedWorlds", "CONDITION_COLUMNS", "REALISTIC", "TEXTURED"]

PAINT_SOURCE = ("Axalta Global Automotive Color Popularity Report 2022 (world production of new cars, "
                "2022): white 35 %, black 19 %, grey 17 %, silver 10 %, blue 7 %, red 7 %, "
                "beige/brown 2 %, green 2 %, yellow/gold 1 %")


@dataclass(frozen=True)
class Paint:
    """A paint family: its market share and its shades as HSV ranges (hue degrees,
    saturation and value 0-1; a hue range may wrap through 0)."""

    name: str
    share: float
    hue: tuple[float, float]
    saturation: tuple[float, float]
    value: tuple[float, float]


#: the paint families and their shares (:data:`PAINT_SOURCE`)
PAINTS: tuple[Paint, ...] = (
    Paint("white", 0.35, (0, 60), (0.00, 0.05), (0.88, 0.98)),
    Paint("black", 0.19, (0, 360), (0.00, 0.15), (0.05, 0.16)),
    Paint("grey", 0.17, (180, 240), (0.00, 0.08), (0.30, 0.55)),
    Paint("silver", 0.10, (180, 240), (0.00, 0.06), (0.60, 0.80)),
    Paint("blue", 0.07, (205, 235), (0.55, 0.90), (0.35, 0.80)),
    Paint("red", 0.07, (352, 368), (0.70, 0.95), (0.50, 0.85)),
    Paint("beige_brown", 0.02, (20, 40), (0.25, 0.60), (0.30, 0.80)),
    Paint("green", 0.02, (90, 160), (0.35, 0.80), (0.25, 0.60)),
    Paint("yellow_gold", 0.01, (40, 56), (0.60, 0.95), (0.75, 0.95)),
)


def paint_names() -> list[str]:
    return [p.name for p in PAINTS]


def _paint(name: str) -> Paint:
    for p in PAINTS:
        if p.name == name:
            return p
    raise ValueError(f"unknown paint {name!r}; allowed: {', '.join(paint_names())}")


def draw_paint(rng: np.random.Generator, names: tuple[str, ...] | None = None) -> tuple[str, tuple[int, int, int]]:
    """(family, RGB 0-255) drawn at the families' shares (only ``names`` if given)."""
    fams = PAINTS if names is None else tuple(_paint(n) for n in names)
    w = np.array([p.share for p in fams], float)
    p = fams[int(rng.choice(len(fams), p=w / w.sum()))]
    h = (rng.uniform(*p.hue) % 360.0) / 360.0
    s, v = rng.uniform(*p.saturation), rng.uniform(*p.value)
    r, g, b = colorsys.hsv_to_rgb(h, s, v)
    return p.name, (int(round(255 * r)), int(round(255 * g)), int(round(255 * b)))


@dataclass(frozen=True)
class RandomizeParams:
    """The ranges of a randomised frame (each ``*_share`` is the share of frames with that
    effect on; ranges are uniform unless said otherwise).

    bodies, paints: the body styles and paint families drawn from.
    sun_elevation_deg: sun above the horizon, degrees; ambient: ambient light share.
    sky_jitter: +- levels added to each channel of the sky's horizon and zenith colours.
    clutter_layouts: number of roadside layouts, each from its own world seed.
    noise_sigma, blur_sigma, vignetting: ranges when on; exposure: log-uniform range;
    gamma: range; jpeg_quality: range when on (whole numbers).
    """

    bodies: tuple[str, ...] = BODIES
    paints: tuple[str, ...] = tuple(p.name for p in PAINTS)
    sun_elevation_deg: tuple[float, float] = (15.0, 75.0)
    ambient: tuple[float, float] = (0.30, 0.65)
    sky_jitter: int = 12
    clutter_layouts: int = 16
    noise_sigma: tuple[float, float] = (1.0, 8.0)
    noise_share: float = 0.75
    blur_sigma: tuple[float, float] = (0.3, 1.5)
    blur_share: float = 0.6
    vignetting: tuple[float, float] = (0.05, 0.4)
    vignetting_share: float = 0.5
    exposure: tuple[float, float] = (0.7, 1.4)
    gamma: tuple[float, float] = (0.8, 1.25)
    jpeg_quality: tuple[int, int] = (50, 95)
    jpeg_share: float = 0.5
    shadows: bool = False
    contact_shadow: tuple[float, float] = (0.0, 0.0)
    asphalt_texture: tuple[float, float] = (0.0, 0.0)
    grass_texture: tuple[float, float] = (0.0, 0.0)
    car_details: bool = False

    @property
    def ground_look_on(self) -> bool:
        """True when any part of the ground's look is switched on."""
        return bool(self.shadows or max(self.contact_shadow) > 0 or max(self.asphalt_texture) > 0
                    or max(self.grass_texture) > 0)

    def __post_init__(self) -> None:
        for b in self.bodies:
            if b not in BODIES:
                raise ValueError(f"unknown car body {b!r}; allowed: {', '.join(BODIES)}")
        if not self.bodies:
            raise ValueError("bodies must name at least one car body")
        for p in self.paints:
            _paint(p)
        if not self.paints:
            raise ValueError("paints must name at least one paint family")
        for name in ("shadows", "car_details"):
            if not isinstance(getattr(self, name), bool):
                raise ValueError(f"{name} must be True or False, got {getattr(self, name)!r}")
        for name in ("contact_shadow", "asphalt_texture", "grass_texture"):
            lo, hi = getattr(self, name)
            if not (math.isfinite(lo) and math.isfinite(hi) and 0.0 <= lo <= hi <= 1.0):
                raise ValueError(f"{name} must be a range 0 <= low <= high <= 1, got {(lo, hi)!r}")
        for name in ("sun_elevation_deg", "ambient", "noise_sigma", "blur_sigma", "vignetting", "exposure",
                     "gamma", "jpeg_quality"):
            lo, hi = getattr(self, name)
            if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
                raise ValueError(f"{name} must be a range low <= high, got {(lo, hi)!r}")
        for name in ("noise_share", "blur_share", "vignetting_share", "jpeg_share"):
            v = getattr(self, name)
            if not 0.0 <= v <= 1.0:
                raise ValueError(f"{name} must be a share in [0, 1], got {v!r}")
        if isinstance(self.clutter_layouts, bool) or not isinstance(self.clutter_layouts, int) \
                or self.clutter_layouts < 1:
            raise ValueError(f"clutter_layouts must be a whole number >= 1, got {self.clutter_layouts!r}")
        if not (0.0 < self.exposure[0] and 0.0 < self.gamma[0]):
            raise ValueError("exposure and gamma ranges must be > 0")
        if not (1 <= self.jpeg_quality[0] and self.jpeg_quality[1] <= 100):
            raise ValueError(f"jpeg_quality must lie in 1..100, got {self.jpeg_quality!r}")


#: the realistic randomised set: the defaults plus the ground's look (every car casts the
#: sun's shadow; contact shadow 0.4-0.8; asphalt grain 0.04-0.16 and grass 0.05-0.25 of
#: spread) and the under-car details (dark underbody, rear-bumper plastic)
REALISTIC = RandomizeParams(shadows=True, contact_shadow=(0.4, 0.8), asphalt_texture=(0.04, 0.16),
                            grass_texture=(0.05, 0.25), car_details=True)

#: the textured randomised set: the defaults plus grain and patches on the asphalt (0-0.16 of
#: spread) and on the grass (0-0.25), no shadow and no under-car details. The ranges start at
#: 0 so that flat ground stays among the car-free frames: a cascade trained with the
#: texture always on (0.04-0.16) boxed 17-29 % of car-free flat-ground views (README, "What
#: makes a render look real to the detector")
TEXTURED = RandomizeParams(asphalt_texture=(0.0, 0.16), grass_texture=(0.0, 0.25))


#: the CSV columns of a frame's draw (:meth:`Conditions.row`)
CONDITION_COLUMNS = ("body", "paint", "color_r", "color_g", "color_b", "sun_azimuth_deg", "sun_elevation_deg",
                     "ambient", "clutter_seed", "noise_sigma", "blur_sigma", "vignetting", "exposure", "gamma",
                     "jpeg_quality", "shadows", "contact_shadow", "asphalt_texture", "grass_texture", "car_details")


@dataclass(frozen=True)
class Conditions:
    """What one frame is rendered in: the car (body, paint family, RGB), the light (sun
    azimuth and elevation in degrees, ambient share, sky colours), the clutter layout's
    world seed and the camera's effects."""

    body: str = "sedan"
    paint: str = "blue"
    color: tuple[int, int, int] = (30, 80, 200)
    sun_azimuth_deg: float = 0.0
    sun_elevation_deg: float = 0.0
    ambient: float = 0.45
    clutter_seed: int = 0
    effects: Effects = field(default_factory=Effects)
    horizon: tuple[int, int, int] | None = None
    zenith: tuple[int, int, int] | None = None
    sun_direction: tuple[float, float, float] | None = None
    ground_look: GroundLook | None = None
    car_details: bool = False

    def sky(self) -> Sky:
        """The Sky of these conditions."""
        d = Sky()
        if self.sun_direction is not None:
            sun = self.sun_direction
        else:
            az, el = math.radians(self.sun_azimuth_deg), math.radians(self.sun_elevation_deg)
            sun = (math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el))
        return Sky(horizon=self.horizon or d.horizon, zenith=self.zenith or d.zenith, sun_direction=sun,
                   ambient=self.ambient)

    def row(self) -> dict:
        """The draw as CSV columns (:data:`CONDITION_COLUMNS`)."""
        e = self.effects
        return {"body": self.body, "paint": self.paint, "color_r": self.color[0], "color_g": self.color[1],
                "color_b": self.color[2], "sun_azimuth_deg": f"{self.sun_azimuth_deg:.2f}",
                "sun_elevation_deg": f"{self.sun_elevation_deg:.2f}", "ambient": f"{self.ambient:.3f}",
                "clutter_seed": self.clutter_seed, "noise_sigma": f"{e.noise_sigma:.3f}",
                "blur_sigma": f"{e.blur_sigma:.3f}", "vignetting": f"{e.vignetting:.3f}",
                "exposure": f"{e.exposure:.3f}", "gamma": f"{e.gamma:.3f}", "jpeg_quality": e.jpeg_quality,
                **_look_row(self.ground_look), "car_details": int(self.car_details)}

    def as_dict(self) -> dict:
        d = asdict(self)
        d["effects"] = asdict(self.effects)
        return d


def _look_row(look: GroundLook | None) -> dict:
    """The ground look's CSV columns (all off when None)."""
    if look is None:
        return {"shadows": 0, "contact_shadow": "0.000", "asphalt_texture": "0.000", "grass_texture": "0.000"}
    return {"shadows": int(look.cast_shadows), "contact_shadow": f"{look.contact_shadow:.3f}",
            "asphalt_texture": f"{look.asphalt_texture:.3f}", "grass_texture": f"{look.grass_texture:.3f}"}


def _jitter(rgb: tuple[int, int, int], rng: np.random.Generator, k: int) -> tuple[int, int, int]:
    return tuple(int(np.clip(c + rng.integers(-k, k + 1), 0, 255)) for c in rgb)


def draw_conditions(rng: np.random.Generator, params: RandomizeParams = RandomizeParams(),
                    base_seed: int = 0) -> Conditions:
    """One frame's conditions drawn from ``rng`` (layout seeds ``base_seed * 1000 + j``)."""
    p = params
    body = p.bodies[int(rng.integers(len(p.bodies)))]
    paint, rgb = draw_paint(rng, p.paints)
    az = float(rng.uniform(0.0, 360.0))
    el = float(rng.uniform(*p.sun_elevation_deg))
    amb = float(rng.uniform(*p.ambient))
    d = Sky()
    horizon, zenith = _jitter(d.horizon, rng, p.sky_jitter), _jitter(d.zenith, rng, p.sky_jitter)
    layout = int(rng.integers(p.clutter_layouts))
    on = rng.uniform(size=4)
    noise = float(rng.uniform(*p.noise_sigma)) if on[0] < p.noise_share else 0.0
    blur = float(rng.uniform(*p.blur_sigma)) if on[1] < p.blur_share else 0.0
    vig = float(rng.uniform(*p.vignetting)) if on[2] < p.vignetting_share else 0.0
    expo = float(math.exp(rng.uniform(math.log(p.exposure[0]), math.log(p.exposure[1]))))
    gam = float(rng.uniform(*p.gamma))
    jpeg = int(rng.integers(p.jpeg_quality[0], p.jpeg_quality[1] + 1)) if on[3] < p.jpeg_share else 0
    fx = Effects(noise_sigma=noise, blur_sigma=blur, vignetting=vig, exposure=expo, gamma=gam, jpeg_quality=jpeg,
                 seed=int(rng.integers(2 ** 31)))
    look = None
    if p.ground_look_on:      # drawn after everything else: the defaults' frames stay as they were
        look = GroundLook(cast_shadows=p.shadows, contact_shadow=float(rng.uniform(*p.contact_shadow)),
                          asphalt_texture=float(rng.uniform(*p.asphalt_texture)),
                          grass_texture=float(rng.uniform(*p.grass_texture)),
                          texture_seed=int(rng.integers(2 ** 31)))
    return Conditions(body=body, paint=paint, color=rgb, sun_azimuth_deg=az, sun_elevation_deg=el, ambient=amb,
                      clutter_seed=int(base_seed) * 1000 + layout, effects=fx, horizon=horizon, zenith=zenith,
                      ground_look=look, car_details=p.car_details)


def paper_conditions(seed: int = 0) -> Conditions:
    """The paper's set: the blue sedan in the default world of ``seed``, its sun, clean frames."""
    from ..scenario.scenarios import BLUE
    d = default_sky()
    el = math.degrees(math.asin(d.sun_direction[2]))
    az = math.degrees(math.atan2(d.sun_direction[1], d.sun_direction[0]))
    return Conditions(body="sedan", paint="blue", color=tuple(BLUE), sun_azimuth_deg=az, sun_elevation_deg=el,
                      ambient=d.ambient, clutter_seed=int(seed), effects=Effects(), sun_direction=d.sun_direction)


def default_sky() -> Sky:
    """The default world's sky (its sun behind-left of the start view)."""
    from ..scenario.scene import DEFAULT_SUN
    return Sky(sun_direction=DEFAULT_SUN)


class ConditionedWorlds:
    """Worlds dressed in a frame's :class:`Conditions`, cached per clutter layout.

    ``world(conditions)`` returns the layout's world (built once by ``world_factory(seed)``)
    with the car object ``car_name`` given the conditions' body and paint (same id, so the
    id image still names it) and the world's sky set. The returned world is shared: dress
    it again for the next frame, do not keep it."""

    def __init__(self, world_factory: Callable[[int], World] | None = None, car_name: str = "car") -> None:
        if world_factory is None:
            from ..scenario.scene import default_world as world_factory
        self.world_factory, self.car_name = world_factory, car_name
        self._worlds: dict[int, World] = {}
        self._dressed: dict[int, tuple] = {}
        self._bodies: dict[str, tuple[trimesh.Trimesh, np.ndarray]] = {}

    def layout(self, seed: int) -> World:
        """The undressed world of a clutter layout (built on first use)."""
        w = self._worlds.get(seed)
        if w is None:
            w = self._worlds[seed] = self.world_factory(int(seed))
            if self.car_name not in w:
                raise ValueError(f"the world has no object named {self.car_name!r}")
        return w

    def _body(self, body: str) -> tuple[trimesh.Trimesh, np.ndarray]:
        """The body's mesh and the mask of its painted faces."""
        got = self._bodies.get(body)
        if got is None:
            a, b = make_car(body, (0, 0, 0)), make_car(body, (255, 255, 255))
            fa = np.asarray(a.visual.face_colors)[:, :3]
            fb = np.asarray(b.visual.face_colors)[:, :3]
            got = self._bodies[body] = (a, np.any(fa != fb, axis=1))
        return got

    def car_mesh(self, body: str, color, details: bool = False) -> trimesh.Trimesh:
        """A copy of the body's mesh painted ``color`` (with the under-car details when asked)."""
        mesh, painted = self._body(body)
        fc = np.asarray(mesh.visual.face_colors).copy()
        fc[painted, :3] = np.asarray(color, dtype=np.uint8)
        m = mesh.copy()
        m.visual = trimesh.visual.ColorVisuals(m, face_colors=fc)
        return with_details(m, body) if details else m

    def world(self, c: Conditions) -> World:
        w = self.layout(c.clutter_seed)
        key = (c.body, tuple(c.color), c.car_details)
        if self._dressed.get(c.clutter_seed) != key:
            w.replace(self.car_name, self.car_mesh(c.body, c.color, c.car_details), closed=True)
            self._dressed[c.clutter_seed] = key
        w.sky = c.sky()
        w.ground_look = c.ground_look
        return w
