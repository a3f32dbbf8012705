# SPDX-License-Identifier: MIT
# case1_reference.py: exact references for Case 1 (the ideal contact-disk model), shared by
# scripts/case1_contact_disk.py and tests/python/test_case1_script.py. Derivations:
# doc/derivations.md §1, §3, §4.
"""Exact Case 1 references: four touching disks, or regular n-gons, in a 2x2 square.

Built on tests/python/reference_geometry.py (the numpy twin of the C++ references, written
independently of the solver); this module only assembles the cluster from it, so nothing is
duplicated. Grains: radius R (n-gon vertices on the circle of radius R, a vertex at angle 0),
centres (+-R, +-R), contact angle 0. All functions take SI values and return SI values.

Pendular (r <= critical radius): the cluster holds 8 wedges (4 in the central pore, 4 outside).
Above the critical radius no air disk of radius r fits in the central pore: it is full, its four
menisci are gone and the 4 outer wedges remain.
"""

import importlib.util
import pathlib

REPO = pathlib.Path(__file__).resolve().parents[1]


def _load_reference_geometry():
    """tests/python/reference_geometry.py, loaded by path (it lives with the tests it backs)."""
    path = REPO / "tests" / "python" / "reference_geometry.py"
    spec = importlib.util.spec_from_file_location("reference_geometry", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


ref = _load_reference_geometry()

R = 1e-5  # grain radius [m] (0.01 mm)
N_SIDES = 36  # the published model's regular 36-gons
TS = 0.07275  # surface tension [N/m] (20 deg C)


# -- grains and reference squares -------------------------------------------------------------


def centres(R=R):
    """Grain centres, anticlockwise from the bottom left."""
    return [(-R, -R), (R, -R), (R, R), (-R, R)]


def centre_square(R=R):
    """The square joining the four centres: water and pore inside it are the central pore's."""
    return [(-R, -R), (R, -R), (R, R), (-R, R)]


def bounding_square(R=R):
    """The 4R x 4R square around the cluster: the reference area of the published Sr."""
    return [(-2 * R, -2 * R), (2 * R, -2 * R), (2 * R, 2 * R), (-2 * R, 2 * R)]


# -- disks (doc §1, §3) ------------------------------------------------------------------------


def disk_radius(alpha, R=R):
    """Meniscus radius of half-filling angle alpha [rad]: r = R (sec alpha - 1)."""
    return ref.touching_disks_radius(R, alpha)


def disk_alpha(r, R=R):
    """Half-filling angle of meniscus radius r: alpha = arccos(R / (R + r))."""
    return ref.touching_disks_alpha(R, r)


def disk_wedge(r, R=R):
    """A_m = R^2 [tan a - a - (sec a - 1)^2 (pi/2 - a)]: one meniscus' water."""
    return ref.touching_disks_meniscus_area(R, disk_alpha(r, R))


def disk_critical_radius(R=R):
    """Central-pore menisci meet at alpha = 45 deg: r_c = R (sqrt 2 - 1)."""
    return ref.four_disks_critical_radius(R)


def disk_pore_area(R=R):
    """Central pore (4 - pi) R^2."""
    return ref.four_disks_pore_area(R)


def disk_bounding_pore_area(R=R):
    """Pore space of the 4R x 4R square: (16 - 4 pi) R^2 = 4 x the central pore."""
    return 4.0 * ref.four_disks_pore_area(R)


def disk_cluster_water(r, R=R):
    """All water of the cluster: 8 A_m while pendular, else the full pore + 4 outer A_m."""
    if r <= disk_critical_radius(R):
        return 8.0 * disk_wedge(r, R)
    return disk_pore_area(R) + 4.0 * disk_wedge(r, R)


def disk_pore_water(r, R=R):
    """Water in the central pore: 4 A_m while pendular, else the whole pore."""
    if r <= disk_critical_radius(R):
        return 4.0 * disk_wedge(r, R)
    return disk_pore_area(R)


def disk_saturation(r, R=R):
    """Central-pore Sr = 4 A_m / ((4 - pi) R^2) (pendular), 1 above r_c."""
    return disk_pore_water(r, R) / disk_pore_area(R)


def published_saturation(alpha):
    """The published Sr = 2/(4 - pi) [tan a - a - (sec a - 1)^2 (pi/2 - a)] (alpha < 45 deg).

    It equals 8 A_m / ((16 - 4 pi) R^2): all menisci over the 4R x 4R square's pore space, half
    the central-pore value."""
    return ref.four_disks_saturation_published(alpha)


# -- regular n-gons (doc §4) ------------------------------------------------------------------


def polygon_wedge(r, R=R, n=N_SIDES):
    """Exact water of one meniscus between two touching regular n-gons (vertex to vertex)."""
    w = ref.polygon_pair_wedge(R, n, 0.0, r, Ts=TS)
    return w["area"]


def polygon_bridge_force(r, R=R, n=N_SIDES):
    """Force of one bridge (both menisci of a contact) on a grain: 2 Ts y0 / r [N/m]."""
    return ref.polygon_pair_wedge(R, n, 0.0, r, Ts=TS)["force"]


def polygon_critical_radius(R=R, n=N_SIDES):
    """Inscribed radius of the central pore: R (sqrt 2 - cos 5 deg) = 0.41802 R for 36-gons."""
    return ref.polygon_pore_inscribed_radius_2x2(R, n)


def polygon_pore_area(R=R, n=N_SIDES):
    """Central pore 4 R^2 - A(n-gon) (a quarter of each grain lies in the centre square)."""
    return 4.0 * R * R - ref.regular_polygon_area(R, n)


def polygon_bounding_pore_area(R=R, n=N_SIDES):
    """Pore space of the 4R x 4R square: 16 R^2 - 4 A(n-gon)."""
    return 16.0 * R * R - 4.0 * ref.regular_polygon_area(R, n)


def polygon_cluster_water(r, R=R, n=N_SIDES):
    """All water of the n-gon cluster: 8 wedges while pendular, else full pore + 4 wedges."""
    w = polygon_wedge(r, R, n)
    if r <= polygon_critical_radius(R, n):
        return 8.0 * w
    return polygon_pore_area(R, n) + 4.0 * w


def polygon_pore_water(r, R=R, n=N_SIDES):
    if r <= polygon_critical_radius(R, n):
        return 4.0 * polygon_wedge(r, R, n)
    return polygon_pore_area(R, n)


def polygon_saturation(r, R=R, n=N_SIDES):
    """Central-pore Sr of the n-gon cluster."""
    return polygon_pore_water(r, R, n) / polygon_pore_area(R, n)


def polygon_jump(R=R, n=N_SIDES):
    """(lower, upper) cluster water at the critical radius: area(r) jumps between the two."""
    rc = polygon_critical_radius(R, n)
    w = polygon_wedge(rc, R, n)
    return 8.0 * w, polygon_pore_area(R, n) + 4.0 * w
