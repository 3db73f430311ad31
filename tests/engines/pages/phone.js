// The framed page comes from this page's own query: phone.html?src=/index.html
document.getElementById("phone").src = new URLSearchParams(location.search).get("src") || "/index.html";
