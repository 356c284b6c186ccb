// Adds "PDF edition" to the theme's download menu: the book's PDF, which `make pdf` copies
// next to the HTML (_build/html/cabletract.pdf). Sphinx writes the path to the output root
// in <html data-content_root>, so the link works from every page, offline and on a server.
document.addEventListener("DOMContentLoaded", function () {
  var root = document.documentElement.dataset.content_root || "";
  var menus = document.querySelectorAll(".dropdown-download-buttons ul");
  menus.forEach(function (menu) {
    var item = document.createElement("li");
    var link = document.createElement("a");
    link.href = root + "cabletract.pdf";
    link.className = "btn btn-sm dropdown-item";
    link.title = "Download the PDF edition of the book";
    link.setAttribute("data-bs-placement", "left");
    link.innerHTML =
      '<span class="btn__icon-container"><i class="fas fa-file-pdf"></i></span>' +
      '<span class="btn__text-container">PDF edition</span>';
    item.appendChild(link);
    menu.insertBefore(item, menu.firstChild);
  });
});
