/* forms.c: the table of momentum forms (forms.h has the pair factor and what each row means). */
#include "scheme/forms.h"

const sphstab__form_type sphstab__forms[SPHSTAB__FORM_COUNT] = {
    [SPHSTAB_FORM_PAPER] = {.name = "paper", .c_T = 1.0, .c_b = 0.0, .own = 0.0, .frozen = 1},
    [SPHSTAB_FORM_ASYMMETRIC] = {.name = "asymmetric", .c_T = 1.0, .c_b = 1.0, .own = 0.0},
    [SPHSTAB_FORM_SYMMETRIC] =
        {.name = "symmetric", .c_T = 2.0, .c_b = 2.0, .own = 1.0, .squared = 1},
    [SPHSTAB_FORM_DIFFERENCE] = {.name = "difference", .c_T = 0.0, .c_b = 0.0, .own = -1.0},
};
